import csv
import math
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from clothsim.io import fabrics
from clothsim.io.fabrics import ALIASES, FABRIC_ALIASES, measured_fabrics, preset, preset_names

SHARED_CSV = Path(__file__).parents[3] / "shared" / "data" / "fabrics.csv"


def csv_rows() -> dict[str, dict[str, str]]:
    text = (resources.files("clothsim") / "data" / "fabrics.csv").read_text(encoding="utf-8")
    return {row["name"]: row for row in csv.DictReader(text.splitlines())}


ROWS = csv_rows()


def test_ten_rows_with_their_densities():
    loaded = measured_fabrics()
    assert sorted(loaded) == sorted(ROWS) and len(loaded) == 10
    for name, row in ROWS.items():
        assert loaded[name].density == float(row["areal_density_kg_m2"])
    assert fabrics.FABRICS == loaded


@pytest.mark.skipif(not SHARED_CSV.exists(), reason="shared data folder not beside the checkout")
def test_packaged_csv_is_the_shared_file():
    text = (resources.files("clothsim") / "data" / "fabrics.csv").read_text(encoding="utf-8")
    assert text == SHARED_CSV.read_text(encoding="utf-8")


@pytest.mark.parametrize("alias", sorted(ALIASES))
def test_aliases_resolve(alias):
    assert preset(alias) == preset(ALIASES[alias])
    assert ALIASES[alias] in ROWS


def test_alias_table():
    assert ALIASES["denim"] == "11oz-black-denim" and ALIASES["silk-like"] == "tango-red-jet-set"
    assert all(alias.reason for alias in FABRIC_ALIASES)
    # the silk-like pick is the lightest polyester with the lowest warp rigidity
    polyester = [row for row in ROWS.values() if row["composition"] == "100% polyester"]
    assert min(polyester, key=lambda r: float(r["areal_density_kg_m2"]))["name"] == ALIASES["silk-like"]
    assert min(polyester, key=lambda r: float(r["bend_warp_N_m"]))["name"] == ALIASES["silk-like"]


@pytest.mark.parametrize("name", sorted(ROWS))
def test_bending_lengths_follow_the_csv(name):
    row = ROWS[name]
    density = float(row["areal_density_kg_m2"])
    material = preset(name)
    for direction, column in [("warp", "bend_warp_N_m"), ("diagonal", "bend_diag_N_m"), ("weft", "bend_weft_N_m")]:
        expected = (float(row[column]) / (density * 9.81)) ** (1 / 3)
        assert material.bending_length(direction) == pytest.approx(expected, rel=1e-12)


def test_denim_warp_stretch_from_the_convention():
    row = ROWS["11oz-black-denim"]
    c11, c22, c12 = float(row["c11_N_m"]), float(row["c22_N_m"]), float(row["c12_N_m"])
    denim = preset("denim")
    # C = [[2 c11, 2 c12], [2 c12, 2 c22]]: uniaxial stiffness C11 - C12^2 / C22, about 410.5 N/m
    assert denim.stretch[0] == pytest.approx(2 * c11 - (2 * c12) ** 2 / (2 * c22), rel=1e-12)
    assert denim.stretch[0] == pytest.approx(410.50, abs=0.01)
    assert denim.shear == pytest.approx(float(row["c33_N_m"]) / 2, rel=1e-12)
    assert denim.poisson == pytest.approx(c12 / c22, rel=1e-12)


def test_only_the_sweat_row_is_clamped():
    for name, row in ROWS.items():
        c11, c22, c12 = (float(row[k]) for k in ("c11_N_m", "c22_N_m", "c12_N_m"))
        coupling = preset(name).membrane_matrix()[0, 1] / 2
        if name == "navy-sparkle-sweat":
            assert c12 * c12 > c11 * c22
            assert coupling == pytest.approx(-0.9 * math.sqrt(c11 * c22), rel=1e-12)
        else:
            assert coupling == pytest.approx(c12, rel=1e-12)


def test_unknown_name_lists_and_suggests():
    with pytest.raises(ValueError, match="unknown preset 'jeanz'") as error:
        preset("jeanz")
    message = str(error.value)
    assert all(name in message for name in preset_names())
    with pytest.raises(ValueError, match="did you mean 'denim'"):
        preset("denin")


def test_names_are_case_insensitive():
    assert preset("Denim") == preset("11oz-black-denim")
    assert len(preset_names()) == 20 and "swimwear" in preset_names()


@pytest.mark.parametrize("name", sorted(ROWS))
def test_membrane_is_positive_definite(name):
    matrix = preset(name).membrane_matrix()
    np.testing.assert_allclose(matrix, matrix.T)
    assert np.linalg.eigvalsh(matrix).min() > 0.0
