"""granvisc.element against `granvisc element --tensor ... --json`: the same records (numbers to
1e-13) for tensors of every kind, every model and friction law, auto; arrays as nested lists of
the single records; the warnings and refusals of the command line."""

import json
import warnings

import numpy as np
import pytest

import granvisc

ADDED = ("granvisc", "document", "units", "scene")  # what the command line adds to a record

TENSORS = {
    "triaxial compression": [-1.1547005383792517, 0.5773502691896258, 0.5773502691896258, 0, 0, 0],
    "rounded, with a trace": [-1.155, 0.577, 0.577, 0, 0, 0],
    "simple shear": [0, 0, 0, 0, 0.5, 0],
    "at rest": [0, 0, 0, 0, 0, 0],
    "general": [0.3, -0.1, -0.2, 0.25, -0.05, 0.12],
    "non-symmetric": [[-1, 0.4, 0], [0, 0, 0.1], [0.2, 0, 1]],
    "huge": [3e150, -1e150, -2e150, 1e150, 0, 5e149],
}
CASES = {
    "three surfaces": {},
    "every model, mu(I)": {"models": "vm,dp,mc,mn,barodesy", "friction": "mu_i", "tau_y": 30.0},
    "regularised mu(I), meridian MN": {"models": ["mn", "dp"], "friction": "mu_i_regularised",
                                       "mn_calibration": "meridian", "phi_deg": 30.0},
    "auto": {"models": "auto", "auto_tolerance": 0.05},
    "a cap that acts": {"nu_max": 1e-3, "rho": 2000.0},
}


def same(a, b, where="record"):
    """Equal JSON values, numbers to 1e-13 relative (the command line's JSON drops up to 4 ulp of
    binary noise, io::denoise)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and sorted(a) == sorted(b), (where, sorted(a), sorted(b))
        for k in a:
            same(a[k], b[k], where + "." + k)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, "%s[%d]" % (where, i))
    elif isinstance(a, float) or isinstance(b, float):
        assert a is not None and b is not None and not isinstance(a, bool), (where, a, b)
        assert abs(a - b) <= 1e-13 * max(abs(a), abs(b)), (where, a, b)
    else:
        assert a == b, (where, a, b)


def cli_record(cli, D, p, case):
    params = dict(case)
    models = params.pop("models", None)
    comps = " ".join(repr(float(x)) for x in np.ravel(D))
    args = ["element", "--tensor", comps, "--p", repr(float(p)), "--json"]
    if models is not None:
        args += ["--models", models if isinstance(models, str) else ",".join(models)]
    code, out, err = cli.run(*args, params=params, call="element")
    assert code == 0, err
    doc = json.loads(out)
    for k in ADDED:
        doc.pop(k)
    return doc, [e[len("granvisc: warning: "):] for e in err]


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("tensor", TENSORS)
def test_a_record_is_element_json(cli, tensor, case):
    D, p = TENSORS[tensor], 1000.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rec = granvisc.element(D, p, **CASES[case])
    doc, their_warnings = cli_record(cli, D, p, CASES[case])
    mine = rec.pop("warnings")
    same(rec, doc)
    ill_posed = [w for w in their_warnings if w.startswith("alpha_reg")]
    assert mine == [w for w in their_warnings if w not in ill_posed]
    assert [str(w.message) for w in caught] == their_warnings
    assert all(w.category is granvisc.GranviscWarning for w in caught)


def test_an_array_gives_nested_records_each_the_single_ones():
    D = np.array(list(TENSORS.values())[:5], dtype=float)  # (5, 6)
    D = np.stack([D, D[::-1] * 2.0])  # (2, 5, 6)
    p = np.array([[10.0], [2000.0]])  # broadcast to (2, 5)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        recs = granvisc.element(D, p, models="dp,mn")
    assert len(recs) == 2 and all(len(r) == 5 for r in recs)
    for i in range(2):
        for j in range(5):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                one = granvisc.element(D[i, j], float(p[i, 0]), models="dp,mn")
            same(recs[i][j], one, "[%d][%d]" % (i, j))
    # one warning per kind over the array, naming the first tensor of the kind (its index in
    # the flattened array) and how many more: traces (the rounded tensor, the general one, whose
    # 0.3 - 0.1 - 0.2 is 2.8e-17, and their doubles), at rest (tensor 3 and its double)
    flat = recs[0] + recs[1]
    traced = [i for i, r in enumerate(flat) if any("has trace" in w for w in r["warnings"])]
    assert traced == [1, 4, 5, 8]
    assert [str(w.message) for w in caught] == ["tensor 1 and 3 more: " + flat[1]["warnings"][0],
                                                "tensor 3 and 1 more: " + flat[3]["warnings"][0]]
    assert flat[8]["warnings"][0] != flat[1]["warnings"][0]  # each record keeps its own numbers
    nine = granvisc.element(np.array(TENSORS["non-symmetric"], dtype=float)[None], [5.0])
    assert isinstance(nine, list) and nine[0]["tensor"]["skew_norm_removed"] > 0


def test_a_tensor_the_command_line_refuses_raises(cli):
    with pytest.raises(ValueError) as e:
        granvisc.element([0, 0, 0, 0, 0.5, 0], -1.0)
    assert str(e.value) == cli.error("element", "--tensor", "0 0 0 0 0.5 0", "--p", "-1")
    with pytest.raises(ValueError, match=r"^geometry\.tensor\[3\]: nan 1/s is out of range: expected a finite number$"):
        granvisc.element([0, 0, 0, np.nan, 0.5, 0], 1.0)
    D = np.zeros((3, 6))
    D[2, 0] = np.inf
    with pytest.raises(ValueError, match=r"^tensor 2: geometry\.tensor\[0\]: inf 1/s is out of range"):
        granvisc.element(D, 1.0)
    with pytest.raises(ValueError) as e:
        granvisc.element([1, 0, -1, 0, 0, 0], 1.0, models="dp,xx")
    assert str(e.value) == cli.error("element", "--tensor", "1 0 -1 0 0 0", "--models", "dp,xx")
    with pytest.raises(ValueError, match=r"^D: shape \(4,\)"):
        granvisc.element([1, 2, 3, 4], 1.0)
    with pytest.raises(TypeError, match="^models: 3 is not a name or a list of names$"):
        granvisc.element([1, 0, -1, 0, 0, 0], 1.0, models=3)
