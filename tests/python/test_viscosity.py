"""granvisc.viscosity, kinematic_viscosity and evaluate against `granvisc element --batch`: the
same numbers to 1e-13 for every registered surface and every friction law, the defaults the
command line's (read from the C library), D's shapes, p's broadcasting."""

import numpy as np
import pytest

import granvisc
from conftest import close

OUTPUTS = ("eta", "nu", "tdev_norm_over_p", "tdev_relative_to_dp")

# Every friction law, the regularised one with I_1^N computed (from C(I)) and given.
LAWS = {
    "constant": {"phi_deg": 31.0},
    "mu_i": {"friction": "mu_i", "mu_s": 0.38, "mu_2": 0.64, "grain_diameter": 1e-3},
    "mu_i_regularised": {"friction": "mu_i_regularised"},
    "mu_i_regularised, I_1^N given": {"friction": "mu_i_regularised", "i_1n": 1e-3, "mu_inf": 0.1},
}


def sample(n, seed):
    """Tensors of magnitudes 1e-6 ... 1e6 (some traceless, some not) with the exact Table 1
    directions, at rest and simple shear first; p from 0.1 Pa to 1e5 Pa."""
    g = np.random.default_rng(seed)
    s = 1 / np.sqrt(3)
    fixed = np.array([[-2 * s, s, s, 0, 0, 0], [-1, 0, 1, 0, 0, 0], [2 * s, -s, -s, 0, 0, 0],
                      [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0.5, 0]])
    D = g.normal(size=(n - len(fixed), 6)) * 10.0 ** g.uniform(-6, 6, size=(n - len(fixed), 1))
    D[::2, 2] = -D[::2, 0] - D[::2, 1]
    D = np.vstack([fixed, D])
    p = 10.0 ** g.uniform(-1, 5, size=n)
    return D, p


@pytest.mark.filterwarnings("ignore::granvisc.GranviscWarning")
@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("model", granvisc.surface_names())
def test_numbers_are_those_of_element_batch(cli, model, law):
    D, p = sample(3000, seed=len(model) + 7 * len(law))
    params = dict(LAWS[law])
    if model == "mn":
        params["mn_calibration"] = "meridian"
    r = granvisc.evaluate(D, p, model=model, **params)
    res, warnings = cli.batch(D, p, model, params)
    for k in OUTPUTS:
        assert close(r[k], res[k + "_" + model]), k
    assert close(r["theta_deg"], res["theta_deg"])
    assert np.isfinite(r["eta"][5:]).all()
    assert np.array_equal(granvisc.viscosity(D, p, model, **params), r["eta"])
    assert np.array_equal(granvisc.kinematic_viscosity(D, p, model, **params), r["nu"])


@pytest.mark.filterwarnings("ignore::granvisc.GranviscWarning")
def test_one_pressure_for_all_is_the_command_lines_p(cli):
    D, _ = sample(500, seed=3)
    for model in granvisc.surface_names():
        r = granvisc.evaluate(D, 250.0, model=model, tau_y=40.0)
        res, _ = cli.batch(D, None, model, {"tau_y": 40.0})
        cli_p, _ = cli.batch(D, np.full(len(D), 250.0), model, {"tau_y": 40.0})
        assert close(r["nu"], cli_p["nu_" + model])
        if model != "vm":  # von Mises with its tau_y does not depend on p
            assert not close(r["nu"], res["nu_" + model])  # the command line's default p is 1 Pa


def test_defaults_are_the_c_librarys_and_the_command_lines(cli):
    d = granvisc.defaults()
    code, out, err = cli.run("element", "--tensor", "0 0 0 0 0.5 0", "--print-scene")
    assert code == 0, err
    import json
    scene = json.loads(out)
    for k in granvisc.scene_keys("viscosity"):
        section, key = k["key"].split(".")
        assert d[k["name"]] == scene[section][key], k["key"]
    # the kernel's default surface (rheology::ViscosityParams), not another of the C interface's own
    assert d["model"] == "dp"
    D, p = sample(300, seed=5)
    given = dict(d)
    model = given.pop("model")
    with pytest.warns(granvisc.GranviscWarning):
        left_out, explicit = granvisc.evaluate(D, p), granvisc.evaluate(D, p, model=model, **given)
    for k in left_out:
        assert np.array_equal(left_out[k], explicit[k], equal_nan=True), k
    with pytest.warns(granvisc.GranviscWarning):
        changed = granvisc.evaluate(D, p, phi_deg=d["phi_deg"] + 1.0)
    assert not np.array_equal(changed["eta"], left_out["eta"])


def test_shapes_and_the_symmetric_part():
    D3 = np.zeros((2, 3, 3, 3))
    D3[..., 0, 0], D3[..., 2, 2] = -1.0, 1.0
    D3[..., 0, 2] = 0.4  # not symmetric: its symmetric part, xz = 0.2
    eta = granvisc.viscosity(D3, 1000.0, model="mc")
    assert eta.shape == (2, 3)
    sym = np.array([-1.0, 0, 1, 0, 0.2, 0])
    assert eta[1, 2] == granvisc.viscosity(sym, 1000.0, model="mc")
    assert granvisc.viscosity(sym, 1000.0).shape == ()
    p = np.array([1.0, 2, 3, 4])
    nu = granvisc.kinematic_viscosity(np.tile(sym, (4, 1)), p, model="mn")
    assert nu.shape == (4,)
    assert np.array_equal(granvisc.kinematic_viscosity(np.tile(sym, (2, 4, 1)), p, "mn"), np.tile(nu, (2, 1)))
    empty = granvisc.evaluate(np.zeros((0, 6)), 1.0)
    assert all(v.shape == (0,) for v in empty.values())
