"""granvisc.collapse and granvisc.shallow (granvisc_run, the C interface's one entry point for
both solvers) against the command line: the same documents field for field, fields that agree
with the documents and with the discrete definitions (the deposit profile is the column sum of
alpha, the sand volume is conserved as the document says), the command line's refusals word for
word, and a clean stop from the progress callback or Ctrl-C."""

import ctypes
import json
import math
import signal
import subprocess

import numpy as np
import pytest

import granvisc
from granvisc import _capi

from conftest import ERROR, EXE

# A fast collapse: the low cylinder at 10 mm cells, two surfaces.
COLLAPSE = {"numerics": {"cell": 0.01}, "effects": {"yield_surface": ["dp", "mn"]}}
# Wall-clock measurements and the threads the machine left idle: not the same in two runs.
VARYING = {"wall_s", "stage_wall_s", "threads"}


def scene_file(tmp_path, scene, name="scene.json"):
    path = tmp_path / name
    path.write_text(json.dumps(scene))
    return str(path)


def same_document(a, b, where="", rtol=1e-13):
    """The two documents hold the same keys and values (numbers to rtol), wall times aside."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (where, sorted(set(a) ^ set(b)))
        for k in a:
            if k not in VARYING:
                same_document(a[k], b[k], where + "." + k, rtol)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same_document(x, y, "%s[%d]" % (where, i), rtol)
    elif isinstance(a, float) or isinstance(b, float):
        assert isinstance(b, (int, float)) and math.isclose(a, b, rel_tol=rtol, abs_tol=0), (where, a, b)
    else:
        assert a == b, (where, a, b)


@pytest.fixture(scope="module")
def collapse_pair(tmp_path_factory):
    """(the command line's --json document, granvisc.collapse's result) of COLLAPSE."""
    tmp = tmp_path_factory.mktemp("collapse")
    r = subprocess.run([EXE, "collapse", "--run", "--json", "--scene", scene_file(tmp, COLLAPSE)],
                       capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout), granvisc.collapse(COLLAPSE, progress=False)


def test_collapse_gives_the_command_lines_document_field_for_field(collapse_pair):
    cli, run = collapse_pair
    assert run["document"]["document"] == "collapse" and run["document"]["units"]
    same_document(cli, run["document"])


def test_collapse_fields_are_at_the_documents_write_times_on_its_grid(collapse_pair):
    _, run = collapse_pair
    doc = run["document"]
    case = doc["case_parameters"]
    assert run["model"] == [r["model"] for r in doc["runs"]] == ["dp", "mn"]
    assert run["r"].shape == (case["cells_r"],) and run["z"].shape == (case["cells_z"],)
    np.testing.assert_allclose(np.diff(run["r"]), case["cell"], rtol=1e-12)
    assert run["r"][0] == pytest.approx(case["cell"] / 2, rel=1e-12)
    for k, r in enumerate(doc["runs"]):
        times = [s["t"] for s in r["snapshots"]]
        np.testing.assert_array_equal(run["time"], times)
        assert times[-1] == case["t_end"]
    shape = (2, len(run["time"]), case["cells_z"], case["cells_r"])
    for name in ("alpha", "u", "w", "p", "normD", "theta_deg", "eta"):  # theta_deg: NaN without sand
        field = run[name] if name != "theta_deg" else run[name][run["alpha"] >= 0.5]
        assert run[name].shape == shape and np.all(np.isfinite(field)), name
    assert run["h"].shape == shape[:2] + shape[3:]
    assert run["alpha"].min() >= 0 and run["alpha"].max() <= 1  # clipped into [0, 1] every step
    assert run["units"]["normD"] == "1/s" and run["units"]["theta_deg"] == "deg" and run["units"]["p"] == "Pa"


def test_collapse_h_is_the_column_sum_of_alpha_and_the_volume_error_is_the_documents(collapse_pair):
    _, run = collapse_pair
    doc = run["document"]
    dz = doc["case_parameters"]["cell"]
    np.testing.assert_allclose(run["h"], run["alpha"].sum(axis=2) * dz, rtol=1e-13, atol=1e-15)
    volume0 = doc["case_parameters"]["sand_volume"]
    for k, r in enumerate(doc["runs"]):
        v_end = 2 * np.pi * np.sum(run["alpha"][k, -1] * run["r"][None, :]) * dz * dz
        assert abs(v_end / volume0 - 1) == pytest.approx(r["volume_error"], rel=1e-6, abs=1e-12)
        # the runout is where the final h(r) falls below the threshold, between the cell centres
        h, rc, thr = run["h"][k, -1], run["r"], doc["case_parameters"]["runout_threshold"]
        i = int(np.argmax(h < thr))
        assert i > 0 and np.all(h[:i] >= thr)
        crossing = rc[i - 1] + (h[i - 1] - thr) / (h[i - 1] - h[i]) * (rc[i] - rc[i - 1])
        assert r["runout"] == pytest.approx(crossing, rel=1e-12)
        # the Lode angle is within [-30, 30] deg in the sand, NaN where there is none (alpha below
        # the default sand_fraction, 0.5)
        th, sand = run["theta_deg"][k], run["alpha"][k] >= 0.5
        assert np.array_equal(np.isnan(th), ~sand)
        assert np.all(np.abs(th[sand]) <= 30 + 1e-9)


@pytest.mark.parametrize("scene, flags", [
    ({"numerics": {"cel": 0.01}}, []),
    ({"numerics": {"cell": -0.01}}, []),
    ({"effects": {"yield_surface": ["dp", "xx"]}}, []),
    ({"material": {"phi_deg": 95}}, []),
    ({"geometry": {"case": "cone"}}, []),
    ({"effects": {"friction": "mu_i_regularised"}, "material": {"mu_d": 0.3, "mu_s": 0.5}}, []),
    ({"output": {"openfoam_model": "mc"}}, []),
])
def test_a_bad_collapse_key_or_value_raises_the_command_lines_message(cli, tmp_path, scene, flags):
    expected = cli.error("collapse", "--run", "--json", "--scene", scene_file(tmp_path, scene), *flags)
    with pytest.raises(ValueError) as e:
        granvisc.collapse(scene, progress=False)
    assert str(e.value) == expected
    # the same as a keyword override over a scene file
    with pytest.raises(ValueError) as e:
        granvisc.collapse(scene_file(tmp_path, {}, "empty.json"), progress=False, **scene)
    assert str(e.value) == expected


def test_a_bad_scene_file_is_refused_as_the_command_line_refuses_it(cli, tmp_path):
    path = tmp_path / "dup.json"
    path.write_text('{"numerics": {"cell": 0.01, "cell": 0.02}}')
    expected = cli.error("collapse", "--run", "--json", "--scene", str(path))
    with pytest.raises(ValueError) as e:
        granvisc.collapse(str(path), progress=False)
    assert str(e.value) == expected
    expected = cli.error("collapse", "--run", "--json", "--scene", str(tmp_path / "missing.json"))
    with pytest.raises(ValueError) as e:
        granvisc.collapse(tmp_path / "missing.json", progress=False)
    assert str(e.value) == expected


def test_keyword_overrides_take_sections_or_dotted_keys_over_the_scene():
    with pytest.raises(ValueError, match="^numerics.cell: 0 m is out of range"):
        granvisc.collapse(COLLAPSE, progress=False, numerics={"cell": 0})
    with pytest.raises(ValueError, match="^numerics.cell: 0 m is out of range"):
        granvisc.collapse(COLLAPSE, progress=False, **{"numerics.cell": 0})
    with pytest.raises(TypeError, match="cell=0.01: expected a section"):
        granvisc.collapse(COLLAPSE, progress=False, cell=0.01)


def test_what_collapse_run_does_not_do_is_refused():
    with pytest.raises(ValueError, match="^geometry.sweep_aspect .*--sweep-aspect"):
        granvisc.collapse({"geometry": {"sweep_aspect": [0.5, 1]}}, progress=False)
    with pytest.raises(ValueError, match="^output.openfoam .*--openfoam DIR"):
        granvisc.collapse({"output": {"openfoam": "case"}}, progress=False)


def test_a_progress_callback_that_returns_true_stops_the_run_cleanly():
    seen = []

    def progress(fraction, time):
        seen.append((fraction, time))
        return fraction > 0.2

    run = granvisc.collapse(COLLAPSE, progress=progress)
    doc = run["document"]
    assert [r["status"] for r in doc["runs"]] == ["interrupted"]  # the first run stopped, the second not run
    fractions = [f for f, _ in seen]
    assert fractions == sorted(fractions) and 0.2 < fractions[-1] < 0.5
    t = doc["runs"][0]["t_reached"]
    assert 0 < t < doc["case_parameters"]["t_end"]
    assert run["time"][-1] == pytest.approx(t, rel=1e-14)  # the state reached is kept (t denoised in the document)
    assert seen[-1][1] == pytest.approx(t, rel=1e-12)


def test_ctrl_c_stops_the_run_cleanly_and_raises_keyboard_interrupt():
    calls = []

    def progress(fraction, time):
        calls.append(fraction)
        if len(calls) == 5:
            signal.raise_signal(signal.SIGINT)  # as Ctrl-C does, in the middle of the run

    with pytest.raises(KeyboardInterrupt):
        granvisc.collapse(COLLAPSE, progress=progress)
    assert len(calls) <= 6  # the run stopped at once: at this call or the next
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_exception_in_the_progress_callback_stops_the_run_and_is_raised():
    def progress(fraction, time):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        granvisc.collapse(COLLAPSE, progress=progress)


def test_a_failed_collapse_raises_run_error_with_the_command_lines_message(cli, tmp_path):
    scene = dict(COLLAPSE, numerics={"cell": 0.01, "max_steps": 3})
    code, out, err = cli.run("collapse", "--run", "--json", "--scene", scene_file(tmp_path, scene))
    assert code == 1 and err[-1].startswith(ERROR)
    with pytest.raises(granvisc.RunError) as e:
        granvisc.collapse(scene, progress=False)
    assert ERROR + str(e.value) == err[-1]
    same_document(json.loads(out), e.value.result["document"])


def files_of(folder):
    """The files of an output folder, relative, with their bytes (restart/ left out)."""
    out = {}
    for f in sorted(folder.rglob("*")):
        rel = f.relative_to(folder)
        if f.is_file() and rel.parts[0] != "restart":
            out[str(rel)] = f.read_bytes()
    return out


def without_folder(doc):
    """The document with its output folder's name taken out (two runs in two folders)."""
    d = json.loads(json.dumps(doc))
    d["output"] = None
    d["scene"]["output"]["folder"] = None
    return d


@pytest.mark.parametrize("stop_at", [0.3, 0.7], ids=["in-the-first-model", "in-the-second-model"])
def test_a_run_stopped_from_python_resumes_and_ends_as_the_run_never_stopped(tmp_path, stop_at):
    whole = granvisc.collapse(COLLAPSE, progress=False, output={"folder": str(tmp_path / "whole")})
    part = tmp_path / "part"
    stopped = granvisc.collapse(COLLAPSE, progress=lambda f, t: f > stop_at, output={"folder": str(part)})
    assert [r["status"] for r in stopped["document"]["runs"]][-1] == "interrupted"
    assert (part / "restart" / "state.json").is_file()
    calls = []
    resumed = granvisc.collapse(resume=part, progress=lambda f, t: calls.append(f))
    assert calls == sorted(calls) and calls[0] >= stop_at - 0.05  # it went on, not from the start
    same_document(without_folder(whole["document"]), without_folder(resumed["document"]), rtol=0)
    assert not (part / "restart").exists()  # a finished study keeps no state
    a, b = files_of(tmp_path / "whole"), files_of(part)
    assert sorted(a) == sorted(b)
    for name in a:
        if name != "summary.json":  # its wall times differ; its numbers are the document's
            assert a[name] == b[name], name
    # the fields of this call's runs (a model finished before the stop is not run again), from
    # where they went on, ending at the whole run's final state
    assert resumed["model"] == whole["model"][-len(resumed["model"]):]
    assert resumed["time"][-1] == whole["time"][-1]
    for k, m in enumerate(resumed["model"]):
        assert np.array_equal(resumed["h"][k, -1], whole["h"][whole["model"].index(m), -1]), m


def test_resume_takes_only_run_control_and_refuses_what_the_command_line_refuses(tmp_path, cli):
    part = tmp_path / "part"
    with pytest.raises(granvisc.RunError):
        granvisc.collapse(COLLAPSE, progress=False, output={"folder": str(part)}, numerics={"cell": 0.01, "max_steps": 5})
    with pytest.raises(ValueError, match=r"^--resume '.*: numerics.cell cannot be given: the scene comes from "
                                         r"the run's restart state"):
        granvisc.collapse(resume=part, numerics={"cell": 0.005}, progress=False)
    with pytest.raises(TypeError, match="scene and resume"):
        granvisc.collapse(COLLAPSE, resume=part, progress=False)
    with pytest.raises(granvisc.RunError, match="step limit"):  # its max_steps still 5: stopped again, at once
        granvisc.collapse(resume=part, progress=False)
    done = granvisc.collapse(resume=part, progress=False, numerics={"max_steps": 100000, "threads": 1})
    assert [r["status"] for r in done["document"]["runs"]] == ["completed", "completed"]
    for folder in (part, tmp_path / "nothere"):  # finished; none: the command line's words
        code, out, err = cli.run("collapse", "--resume", str(folder))
        assert code == 2 and out == "" and err[-1].startswith(ERROR)
        with pytest.raises(ValueError) as e:
            granvisc.collapse(resume=folder, progress=False)
        assert ERROR + str(e.value) == err[-1]


SHALLOW_1D = {"geometry": {"mode": "1d"}, "numerics": {"nz": 32}}
SHALLOW_Q2D = {"geometry": {"eps": [0.02]}, "effects": {"yield_surface": ["dp", "mn"]}, "numerics": {"nz": 16}}


@pytest.mark.parametrize("scene", [SHALLOW_1D, SHALLOW_Q2D], ids=["1d", "quasi2d"])
def test_shallow_gives_the_command_lines_document_field_for_field(cli, tmp_path, scene):
    code, out, err = cli.run("shallow", "--json", "--scene", scene_file(tmp_path, scene))
    assert code == 0, err
    run = granvisc.shallow(scene, progress=False)
    same_document(json.loads(out), run["document"])


def test_shallow_1d_gives_u_of_z_whose_error_is_the_documents():
    run = granvisc.shallow(SHALLOW_1D, progress=False)
    doc = run["document"]
    assert run["model"] == [r["model"] for r in doc["runs"]]
    assert run["z"].shape == (32,) and run["u"].shape == run["u_exact"].shape == (len(run["model"]), 32)
    depth = doc["params"]["depth"]
    np.testing.assert_allclose(run["z"], (np.arange(32) + 0.5) * depth / 32, rtol=1e-12)
    for k, r in enumerate(doc["runs"]):
        err = np.max(np.abs(run["u"][k] - run["u_exact"][k])) / r["surface_velocity_exact"]
        assert err == pytest.approx(r["error_max_rel"], rel=1e-9)
        assert np.all(np.diff(run["u"][k]) > 0)  # faster towards the surface


@pytest.mark.parametrize("scene", [{"geometry": {"mode": "2d"}}, {"numerics": {"nz": 1}},
                                   {"geometry": {"mode": "1d", "slope": 20}}])
def test_a_bad_shallow_key_or_value_raises_the_command_lines_message(cli, tmp_path, scene):
    expected = cli.error("shallow", "--json", "--scene", scene_file(tmp_path, scene))
    with pytest.raises(ValueError) as e:
        granvisc.shallow(scene, progress=False)
    assert str(e.value) == expected


def test_the_c_entry_points_refuse_an_unknown_command_or_folder_and_free_null():
    lib = _capi.lib
    res = lib.granvisc_run(b"element", None, None, _capi.PROGRESS(), None)
    try:
        assert lib.granvisc_result_status(res) == _capi.REFUSED
        assert _capi.text(lib.granvisc_result_message(res)) == "command 'element': expected collapse or shallow"
        assert lib.granvisc_result_arrays(res) == 0 and _capi.text(lib.granvisc_result_document(res)) == ""
        assert lib.granvisc_result_array_name(res, 0) is None
    finally:
        lib.granvisc_result_free(res)
    lib.granvisc_result_free(None)
    assert lib.granvisc_result_status(None) == _capi.REFUSED
    for folder, keys, message in [(None, None, "folder '': expected the output folder of a stopped collapse run"),
                                  (b"x", b"[1]", "--resume 'x': the scene keys must be a JSON object of sections"),
                                  (b"x", b"{\"numerics\": 1}", "--resume 'x': numerics: expected an object of keys")]:
        res = lib.granvisc_resume(folder, keys, _capi.PROGRESS(), None)
        try:
            assert lib.granvisc_result_status(res) == _capi.REFUSED
            assert _capi.text(lib.granvisc_result_message(res)) == message
            assert lib.granvisc_result_arrays(res) == 0 and _capi.text(lib.granvisc_result_document(res)) == ""
        finally:
            lib.granvisc_result_free(res)


def test_the_c_entry_point_gives_named_arrays_with_units_and_shapes():
    lib = _capi.lib
    res = lib.granvisc_run(b"shallow", None, json.dumps(SHALLOW_1D).encode(), _capi.PROGRESS(), None)
    try:
        assert lib.granvisc_result_status(res) == _capi.COMPLETED
        names = [_capi.text(lib.granvisc_result_array_name(res, i)) for i in range(lib.granvisc_result_arrays(res))]
        assert names[:3] == ["dp/z", "dp/u", "dp/u_exact"]
        ndim = _capi._sz()
        shape = ctypes.POINTER(_capi._sz)()
        assert lib.granvisc_result_array(res, 1, ctypes.byref(ndim), ctypes.byref(shape))
        assert ndim.value == 1 and shape[0] == 32
        assert _capi.text(lib.granvisc_result_array_unit(res, 1)) == "m/s"
    finally:
        lib.granvisc_result_free(res)


def test_shallow_quasi2d_gives_depth_profiles_that_agree_with_its_stations():
    run = granvisc.shallow(SHALLOW_Q2D, progress=False)
    doc = run["document"]
    assert run["model"] == [r["model"] for r in doc["runs"]] == ["dp", "mn"]
    np.testing.assert_array_equal(run["eps"], [r["eps"] for r in doc["runs"]])
    nf = SHALLOW_Q2D["numerics"]["nz"] + 1
    np.testing.assert_allclose(run["sigma"], np.linspace(0, 1, nf), rtol=0, atol=1e-15)
    params = doc["params"]
    rho, g, zeta = params["rho"], params["gravity"], np.radians(params["slope_deg"])
    for k, r in enumerate(doc["runs"]):
        st = r["stations"]
        assert run["x"].shape[1] == len(st) and run["p"].shape[1:] == (len(st), nf)
        np.testing.assert_allclose(run["x"][k], [s["x"] for s in st], rtol=1e-12)
        # the bed face's shear stress is the station's basal shear stress
        np.testing.assert_allclose(run["tau_xz"][k, :, 0], [s["basal_shear_stress"] for s in st], rtol=1e-12)
        # hydrostatic: rho g cos(zeta) h at the bed, 0 at the surface
        np.testing.assert_allclose(run["p"][k, :, 0], [rho * g * np.cos(zeta) * s["depth"] for s in st], rtol=1e-12)
        assert np.all(np.abs(run["p"][k, :, -1]) <= 1e-12 * run["p"][k, :, 0])
        assert np.all(np.abs(run["theta_deg"][k]) <= 30 + 1e-9) and np.all(run["normD"][k] >= 0)
        # |theta| over the flowing faces (||D|| >= flow_floor max ||D||) is at most the station's
        # max |theta|, which also takes the edge of the flowing region between two faces
        nd, th = run["normD"][k], np.abs(run["theta_deg"][k])
        flowing = (nd >= doc["options"]["flow_floor"] * nd.max(axis=1, keepdims=True)) & (nd > 0)
        largest = np.where(flowing, th, 0).max(axis=1)
        assert np.all(largest <= np.array([s["lode_max_deg"] for s in st]) * (1 + 1e-12) + 1e-12)
        assert np.any(largest > 0)


def test_shallow_quasi2d_gives_u_of_z_consistent_with_the_stations_flux_and_surface_velocity():
    run = granvisc.shallow(SHALLOW_Q2D, progress=False)
    doc = run["document"]
    nz = SHALLOW_Q2D["numerics"]["nz"]
    assert run["units"]["u"] == "m/s" and run["units"]["z"] == "m"
    for k, r in enumerate(doc["runs"]):
        st = r["stations"]
        u, z = run["u"][k], run["z"][k]
        assert u.shape == z.shape == (len(st), nz + 1)
        np.testing.assert_allclose(run["depth"][k], [s["depth"] for s in st], rtol=1e-12)
        np.testing.assert_allclose(z, run["depth"][k][:, None] * run["sigma"][None, :], rtol=1e-14)
        assert np.all(np.abs(u[:, 0]) <= 1e-12 * u[:, -1])  # no slip (an algebraic row, to IDA's tolerance)
        np.testing.assert_allclose(u[:, -1], [s["surface_velocity"] for s in st], rtol=1e-12)
        assert np.all(np.diff(u, axis=1) >= 0)  # faster towards the surface
        # the flux per unit width: the faces' trapezoidal rule against the solver's midpoint
        # sum, whose difference is O(dz^2) (half a cell at the bed)
        trapezoid = np.trapz(u, z, axis=1) / run["depth"][k]
        mean = np.array([s["mean_velocity"] for s in st])
        gap = mean - trapezoid
        assert np.all(gap >= 0) and np.all(gap <= u[:, 1] / nz)


def test_a_stop_from_the_callback_ends_a_quasi2d_sweep_within_a_step():
    calls = []

    def progress(fraction, time):
        calls.append(fraction)
        return len(calls) >= 20

    scene = dict(SHALLOW_Q2D, geometry={"eps": [0.01, 0.02, 0.05]})
    run = granvisc.shallow(scene, progress=progress)
    assert run["document"] == {}  # a stopped sweep gives no document
    assert len(calls) == 20  # not asked again once it said stop
    assert all(f < 1 for f in calls)


def test_ctrl_c_stops_a_quasi2d_sweep_and_raises_keyboard_interrupt():
    calls = []

    def progress(fraction, time):
        calls.append(fraction)
        if len(calls) == 10:
            signal.raise_signal(signal.SIGINT)

    scene = dict(SHALLOW_Q2D, geometry={"eps": [0.01, 0.02, 0.05]})
    with pytest.raises(KeyboardInterrupt, match="runs of the sweep"):
        granvisc.shallow(scene, progress=progress)
    assert len(calls) <= 11  # at this call or the next
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_shallow_output_folder_writes_what_out_writes(tmp_path):
    folder = tmp_path / "layer"
    run = granvisc.shallow(SHALLOW_Q2D, progress=False, output={"folder": str(folder)})
    out = run["document"]["output"]
    assert out["folder"] == str(folder)
    assert sorted(p.name for p in folder.iterdir()) == sorted(out["files"])
    assert json.loads((folder / "summary.json").read_text()) == run["document"]
    with pytest.raises(ValueError, match="exists"):  # refused without force, as --out refuses it
        granvisc.shallow(SHALLOW_Q2D, progress=False, output={"folder": str(folder)})
