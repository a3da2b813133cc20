import numpy as np
import pytest

from clothsim.core.errors import SceneError
from clothsim.io.mesh import read_cloth_mesh

# a 2 x 2-quad sheet whose uv is cut along x = 1: the left column of quads uses u in [0, 0.5], the right
# one starts again at u = 0.6, so the middle vertices (x = 1) carry two texture coordinates
SEAM_OBJ = """\
v 0 0 0
v 1 0 0
v 2 0 0
v 0 1 0
v 1 1 0
v 2 1 0
v 0 2 0
v 1 2 0
v 2 2 0
vt 0 0
vt 0.5 0
vt 1 0
vt 0 0.5
vt 0.5 0.5
vt 1 0.5
vt 0 1
vt 0.5 1
vt 1 1
vt 0.6 0
vt 0.6 0.5
vt 0.6 1
f 1/1 2/2 5/5 4/4
f 2/10 3/3 6/6 5/11
f 4/4 5/5 8/8 7/7
f 5/11 6/6 9/9 8/12
"""


def test_uv_seam_does_not_split_the_cloth(tmp_path):
    path = tmp_path / "seam.obj"
    path.write_text(SEAM_OBJ)
    vertices, triangles, corner_uv = read_cloth_mesh(path)
    assert vertices.dtype == np.float64 and triangles.dtype == np.int32 and corner_uv.dtype == np.float64
    grid = np.array([(i, j, 0) for j in range(3) for i in range(3)], dtype=np.float64)
    np.testing.assert_array_equal(vertices, grid)  # merged, in the order of the file's v lines
    assert triangles.shape == (8, 3) and corner_uv.shape == (8, 3, 2)
    # one connected sheet: 9 vertices, 16 edges, 8 faces, V - E + F = 1
    edges = np.unique(np.sort(triangles[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0)
    assert len(edges) == 16
    # every corner keeps the uv of its own face: the middle column has u = 0.5 on the left, 0.6 on the right
    centroid_x = vertices[triangles].mean(axis=1)[:, 0]
    for t, tri in enumerate(triangles):
        for c, vertex in enumerate(tri):
            x, y = vertices[vertex, :2]
            expected_u = x / 2 if centroid_x[t] < 1.0 or x != 1.0 else 0.6
            np.testing.assert_allclose(corner_uv[t, c], (expected_u, y / 2))
    # triangles keep the file's counter-clockwise order (normal +z)
    corners = vertices[triangles]
    assert np.all(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])[:, 2] > 0.0)


def test_obj_without_vt_has_no_uv(tmp_path):
    path = tmp_path / "square.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    vertices, triangles, corner_uv = read_cloth_mesh(path)
    assert corner_uv is None
    assert vertices.shape == (4, 3) and triangles.shape == (2, 3)
    np.testing.assert_allclose(
        sorted(map(tuple, vertices[triangles].mean(axis=1)[:, :2])), [(1 / 3, 2 / 3), (2 / 3, 1 / 3)]
    )


def test_stl_facets_are_welded(tmp_path):
    # STL stores three vertices per facet: without welding the two triangles would not touch
    facet = "facet normal 0 0 1\nouter loop\n{}\nendloop\nendfacet\n"
    corners = [((0, 0, 0), (1, 0, 0), (1, 1, 0)), ((0, 0, 0), (1, 1, 0), (0, 1, 0))]
    text = "solid sheet\n"
    for tri in corners:
        text += facet.format("\n".join("vertex {} {} {}".format(*p) for p in tri))
    path = tmp_path / "sheet.stl"
    path.write_text(text + "endsolid sheet\n")
    vertices, triangles, corner_uv = read_cloth_mesh(path)
    assert corner_uv is None
    assert vertices.shape == (4, 3)
    assert len(set(triangles[0]) & set(triangles[1])) == 2  # the shared diagonal


def test_missing_file_raises_scene_error(tmp_path):
    with pytest.raises(SceneError, match="cannot read mesh"):
        read_cloth_mesh(tmp_path / "nowhere.obj")


def test_degenerate_triangle_raises_scene_error_naming_it(tmp_path):
    path = tmp_path / "line.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n")
    with pytest.raises(SceneError, match=r"line\.obj: triangle 1 is degenerate"):
        read_cloth_mesh(path)


def test_file_without_faces_raises_scene_error(tmp_path):
    path = tmp_path / "points.obj"
    path.write_text("v 0 0 0\nv 1 0 0\n")
    with pytest.raises(SceneError, match=r"points\.obj: the file holds no triangles"):
        read_cloth_mesh(path)
