import numpy as np
import pytest

from clothsim.geometry.pins import select_pinned

NX, NY = 5, 4


def pins(*selectors):
    return select_pinned(list(selectors), (NX, NY), NX * NY).tolist()


def test_edges():
    assert pins("edge:left") == [i * NX for i in range(NY)]
    assert pins("edge:right") == [NX - 1 + i * NX for i in range(NY)]
    assert pins("edge:bottom") == list(range(NX))
    assert pins("edge:top") == list(range(NX * (NY - 1), NX * NY))


def test_corners_in_either_word_order():
    assert pins("corner:left-bottom") == [0]
    assert pins("corner:right-bottom") == [NX - 1]
    assert pins("corner:left-top") == [NX * (NY - 1)]
    assert pins("corner:top-right") == [NX * NY - 1]


def test_ranges_indices_and_union():
    assert pins("i:1-2") == sorted([1, 2, 6, 7, 11, 12, 16, 17])
    assert pins("j:3") == list(range(15, 20))
    assert pins("index:7", "index:7", "corner:left-bottom") == [0, 7]
    assert pins() == []
    assert select_pinned(["edge:top"], (NX, NY), NX * NY).dtype == np.int32


@pytest.mark.parametrize(
    "selector",
    ["edge:middle", "corner:left-right", "corner:left", "i:3-1", "i:0-5", "j:x", "index:20", "index:-1", "top"],
)
def test_bad_selectors_are_named(selector):
    with pytest.raises(ValueError, match=selector.replace("-", r"\-")):
        select_pinned([selector], (NX, NY), NX * NY)


def test_grid_selectors_need_a_grid():
    with pytest.raises(ValueError, match="needs a grid"):
        select_pinned(["edge:left"], None, 10)
    assert select_pinned(["index:3"], None, 10).tolist() == [3]
