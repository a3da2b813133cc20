from clothsim.core.kernel_cache import package_stamp, sources_stamp
from clothsim.solvers.symplectic_euler import symplectic_euler_kernel


def test_stamp_changes_when_any_source_changes(tmp_path):
    (tmp_path / "sim").mkdir()
    helper = tmp_path / "sim" / "springs.py"
    helper.write_text("K = 1\n")
    (tmp_path / "solver.py").write_text("from sim.springs import K\n")
    before = sources_stamp(tmp_path)
    helper.write_text("K = 2\n")
    assert sources_stamp(tmp_path) != before
    helper.write_text("K = 1\n")
    assert sources_stamp(tmp_path) == before


def test_the_stamp_covers_the_kernel_layers_only(tmp_path):
    for layer in ("sim", "io"):
        (tmp_path / layer).mkdir()
        (tmp_path / layer / "module.py").write_text("K = 1\n")
    before = sources_stamp(tmp_path, ("sim",))
    (tmp_path / "io" / "module.py").write_text("K = 2\n")
    assert sources_stamp(tmp_path, ("sim",)) == before
    (tmp_path / "sim" / "module.py").write_text("K = 2\n")
    assert sources_stamp(tmp_path, ("sim",)) != before


def test_solver_kernels_are_stamped_with_the_kernel_layers():
    locator = symplectic_euler_kernel._cache._impl._locator
    assert locator.get_source_stamp() == package_stamp()
