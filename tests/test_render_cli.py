"""`bezraster render`: bad inputs as a new user makes them, batches, workers, atomic files."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from PIL import Image

from bezraster.tools import batch
from bezraster.tools.cli import main
from goldens import layout

REPO = Path(__file__).resolve().parents[1]

GOOD = {"width": 32, "height": 16, "background": "white",
        "shapes": [{"path": "M 2 2 L 30 2 L 16 14 Z", "fill": "#ff0000",
                    "stroke": "#000", "stroke_width": 1.5}]}

# (file content, what the message must say), as a new user would get them wrong
BAD_INPUTS = {
    "empty": ("", "not a scene: the file is empty"),
    "invalid_json": ('{"width": 32, "height": 16,, "shapes": []}',
                     "invalid JSON at line 1, column 28"),
    "wrong_type": ('{"width": 32, "height": 16, "shapes": [{"path": 5, "fill": "red"}]}',
                   "shapes[0].path: 5 is not of type 'string'"),
    "negative_width": ('{"width": -32, "height": 16, "shapes": []}',
                       "width: -32 is less than or equal to the minimum of 0"),
    "nan_string": ('{"width": 32, "height": 16, "shapes": [{"curves": [[[0, 0], ["NaN", 4]]]}]}',
                   "shapes[0].curves[0][1][0]: 'NaN' is not of type 'number'"),
    "nan_literal": ('{"width": 32, "height": 16, "shapes": [{"path": "M 0 0 L 4 4", '
                    '"stroke": "red", "stroke_width": NaN}]}',
                    "shapes[0].stroke_width: nan is not a finite number"),
    "huge_coordinates": ('{"width": 32, "height": 16, "shapes": [{"curves": '
                         '[[[0, 0], [1e308, 1e308], [4, 4]]], "fill": "red"}]}',
                         "shapes[0].curves[0][1]: (1e+308, 1e+308) is beyond the supported range"),
    "huge_canvas": ('{"width": 100000, "height": 100000, "shapes": []}',
                    "width: 100000 pixels is over the limit of 65536 pixels a side"),
    "unknown_keys": ('{"width": 32, "height": 16, "shapes": [{"path": "M 0 0 L 4 4 Z", '
                     '"colour": "red"}]}', "shapes[0].colour: unknown key"),
}


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def write(folder: Path, name: str, content) -> Path:
    f = folder / name
    f.write_text(content if isinstance(content, str) else json.dumps(content))
    return f


def pngs(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.suffix == ".png")


def leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith(".bezraster-"))


# --------------------------------------------------------------- bad inputs
@pytest.mark.parametrize("name", sorted(BAD_INPUTS))
def test_bad_input_is_refused_quickly_naming_the_place(tmp_path, name):
    content, message = BAD_INPUTS[name]
    src = write(tmp_path, f"{name}.json", content)
    out = tmp_path / "out.png"
    start = time.perf_counter()
    result = invoke("render", src, "-o", out)
    elapsed = time.perf_counter() - start
    assert result.exit_code == 2, result.output
    assert f"bezraster: {src}: " in result.output and message in result.output, result.output
    assert "0 rendered, 1 failed" in result.output
    assert elapsed < 1.0
    assert not out.exists() and leftovers(tmp_path) == []


def test_all_bad_inputs_in_a_fresh_process_within_a_second_each(tmp_path):
    """The whole user experience, interpreter start and imports included."""
    folder = tmp_path / "bad"
    folder.mkdir()
    for name, (content, _) in BAD_INPUTS.items():
        write(folder, f"{name}.json", content)
    out = tmp_path / "out"
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "bezraster", "render", str(folder), "-o", str(out),
                           "--jobs", "1"], capture_output=True, text=True, cwd=REPO, timeout=60)
    elapsed = time.perf_counter() - start
    assert proc.returncode == 2, proc.stderr
    for name, (_, message) in BAD_INPUTS.items():
        assert f"{name}.json: " in proc.stderr and message in proc.stderr
    assert f"0 rendered, {len(BAD_INPUTS)} failed" in proc.stderr
    assert not out.exists() or pngs(out) == []
    assert elapsed < 1.0 * len(BAD_INPUTS)


@pytest.mark.parametrize("args,message", [
    (["missing.json"], "missing.json: no such file or folder"),
    (["notes.txt"], "notes.txt: not a .json scene or an .svg file"),
    (["a.json", "--tolerance", "-1"], "--tolerance"),
    (["a.json", "--scale", "0"], "--scale"),
    (["a.json", "--scale", "nan"], "--scale"),
    (["a.json", "--background", "blu"], "--background"),
    (["a.json", "--jobs", "0"], "--jobs"),
    (["emptydir"], "emptydir: no .json or .svg files in this folder"),
])
def test_usage_errors_exit_2_and_render_nothing(tmp_path, monkeypatch, args, message):
    monkeypatch.chdir(tmp_path)
    write(tmp_path, "a.json", GOOD)
    write(tmp_path, "notes.txt", "hello")
    (tmp_path / "emptydir").mkdir()
    result = invoke("render", *args, "-o", "out.png")
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert not (tmp_path / "out.png").exists()


def test_two_inputs_writing_one_name_are_refused(tmp_path):
    for sub in ("a", "b"):
        (tmp_path / sub).mkdir()
        write(tmp_path / sub, "same.json", GOOD)
    out = tmp_path / "out"
    result = invoke("render", tmp_path / "a" / "same.json", tmp_path / "b" / "same.json", "-o", out)
    assert result.exit_code == 2
    assert "would both write" in result.output and "same.png" in result.output
    assert not out.exists()
    write(tmp_path / "a", "same.svg", "<svg/>")
    assert invoke("render", tmp_path / "a", "-o", out).exit_code == 2


SVG_GOOD = '<svg xmlns="http://www.w3.org/2000/svg" width="8" height="8"><rect width="4" height="4"/></svg>'


@pytest.mark.parametrize("ext", [".json", ".svg"])
@pytest.mark.parametrize("how", ["same name", "dot-dot", "symlink", "hard link", "folder link"])
def test_an_output_that_is_an_input_is_refused_and_the_input_kept(tmp_path, ext, how):
    """-o a.json for the input a.json once replaced the scene by a PNG, exit 0."""
    (tmp_path / "sub").mkdir()
    src = write(tmp_path, "a" + ext, GOOD if ext == ".json" else SVG_GOOD)
    before = src.read_bytes()
    inputs = [src]
    if how == "same name":
        out = src
    elif how == "dot-dot":
        out = tmp_path / "sub" / ".." / src.name
    elif how == "symlink":
        out = tmp_path / "link.png"
        out.symlink_to(src)
    elif how == "hard link":
        out = tmp_path / "other.png"
        os.link(src, out)
    else:  # a folder of inputs whose target a.png is a link to the input
        (tmp_path / "a.png").symlink_to(src)
        write(tmp_path, "b" + ext, GOOD if ext == ".json" else SVG_GOOD)
        inputs, out = [tmp_path], tmp_path
    result = invoke("render", *inputs, "-o", out)
    assert result.exit_code == 2, result.output
    assert "is the input" in result.output and "wrote" not in result.output, result.output
    assert src.read_bytes() == before
    assert leftovers(tmp_path) == [] and not (tmp_path / "b.png").exists()


def test_several_inputs_need_a_folder(tmp_path):
    a, b = write(tmp_path, "a.json", GOOD), write(tmp_path, "b.json", GOOD)
    result = invoke("render", a, b, "-o", tmp_path / "x.png")
    assert result.exit_code == 2 and "need a folder" in result.output
    (tmp_path / "file").write_text("")
    assert invoke("render", a, b, "-o", tmp_path / "file").exit_code == 2


# ------------------------------------------------------------------- outputs
def test_one_input_to_a_file_with_metadata(tmp_path):
    src = write(tmp_path, "tri.json", GOOD)
    out = tmp_path / "picture.png"
    result = invoke("render", src, "-o", out, "--tolerance", "0.05")
    assert result.exit_code == 0, result.output
    image = Image.open(out)
    assert image.size == (32, 16) and image.mode == "RGBA"
    assert image.text["Software"].startswith("bezraster ")
    assert image.text["bezraster:tolerance"] == "0.05"
    assert image.text["bezraster:source"] == "tri.json"
    assert tuple(np.asarray(image)[6, 16]) == (255, 0, 0, 255)
    assert (out.stat().st_mode & 0o777) == (0o666 & ~_umask())


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_scale_and_background_options(tmp_path):
    src = write(tmp_path, "tri.json", GOOD)
    out = tmp_path / "big.png"
    assert invoke("render", src, "-o", out, "--scale", "2", "--background", "#00f").exit_code == 0
    pixels = np.asarray(Image.open(out))
    assert pixels.shape == (32, 64, 4)
    assert tuple(pixels[0, 0]) == (0, 0, 255, 255) and tuple(pixels[12, 32]) == (255, 0, 0, 255)
    assert invoke("render", src, "-o", out, "--background", "none").exit_code == 0
    assert tuple(np.asarray(Image.open(out))[0, 0]) == (0, 0, 0, 0)


def test_folder_input_renders_each_scene_under_its_own_name(tmp_path):
    folder = tmp_path / "scenes"
    folder.mkdir()
    for i, color in enumerate(["#f00", "#0f0", "#00f"]):
        write(folder, f"s{i}.json", {**GOOD, "shapes": [{**GOOD["shapes"][0], "fill": color}]})
    write(folder, "README.txt", "not a scene")
    out = tmp_path / "out"  # created
    result = invoke("render", folder, "-o", out, "--jobs", "1")
    assert result.exit_code == 0, result.output
    assert pngs(out) == ["s0.png", "s1.png", "s2.png"]
    assert tuple(np.asarray(Image.open(out / "s1.png"))[6, 16]) == (0, 255, 0, 255)
    assert "3 rendered, 0 failed" in result.output


def test_single_input_into_an_existing_folder(tmp_path):
    src = write(tmp_path, "tri.json", GOOD)
    (tmp_path / "out").mkdir()
    assert invoke("render", src, "-o", tmp_path / "out").exit_code == 0
    assert pngs(tmp_path / "out") == ["tri.png"]


def test_one_bad_file_among_good_ones(tmp_path):
    folder = tmp_path / "scenes"
    folder.mkdir()
    write(folder, "a_good.json", GOOD)
    write(folder, "b_bad.json", {**GOOD, "width": -1})
    write(folder, "c_good.json", GOOD)
    out = tmp_path / "out"
    result = invoke("render", folder, "-o", out, "--jobs", "2")
    assert result.exit_code == 1, result.output
    assert pngs(out) == ["a_good.png", "c_good.png"]
    assert f"{folder / 'b_bad.json'}: width: -1 is less than or equal to the minimum of 0" \
        in result.output
    assert "2 rendered, 1 failed" in result.output
    assert leftovers(out) == []


def test_a_failed_render_never_replaces_a_good_file(tmp_path):
    src = write(tmp_path, "tri.json", GOOD)
    out = tmp_path / "tri.png"
    assert invoke("render", src, "-o", out).exit_code == 0
    before = out.read_bytes()
    src.write_text('{"width": 32, "height": 16, "shapes": [{"path": "M 0 0 L"}]}')
    assert invoke("render", src, "-o", out).exit_code == 2
    assert out.read_bytes() == before and leftovers(tmp_path) == []


def test_unwritable_target_is_a_failure_not_a_crash(tmp_path):
    src = write(tmp_path, "tri.json", GOOD)
    (tmp_path / "blocker").write_text("a file where a folder should be")
    result = invoke("render", src, "-o", tmp_path / "blocker" / "tri.png")
    assert result.exit_code == 1 and "cannot write" in result.output, result.output


def test_jobs_2_writes_the_same_bytes_as_jobs_1(tmp_path):
    names = ["cubic_blob", "glyph_sans_12px", "alpha_three_circles", "degree_quartic_quintic",
             "transform_skew_and_mirror"]
    inputs = [layout.case_file(n) for n in names]
    one, two = tmp_path / "one", tmp_path / "two"
    assert invoke("render", *inputs, "-o", one, "--jobs", "1").exit_code == 0
    result = invoke("render", *inputs, "-o", two, "--jobs", "2")
    assert result.exit_code == 0, result.output
    assert pngs(one) == pngs(two) == sorted(f"{n}.png" for n in names)
    for name in pngs(one):
        assert (one / name).read_bytes() == (two / name).read_bytes()


def test_example_still_renders(tmp_path):
    out = tmp_path / "example.png"
    assert invoke("render", "--example", "-o", out).exit_code == 0
    assert Image.open(out).size == (640, 360)


def test_schema_command_prints_the_schema():
    result = invoke("schema")
    assert result.exit_code == 0
    from bezraster.scene_schema import schema
    assert json.loads(result.output) == schema()


# ----------------------------------------------------------------- SVG inputs
def test_bad_svg_is_named_once_and_skipped(tmp_path):
    bad = write(tmp_path, "broken.svg", "<svg")
    good = write(tmp_path, "good.json", GOOD)
    out = tmp_path / "out"
    result = invoke("render", bad, good, "-o", out, "--jobs", "1")
    assert result.exit_code == 1
    assert pngs(out) == ["good.png"]
    line = next(l for l in result.output.splitlines() if "broken.svg" in l)
    assert line.startswith(f"bezraster: {bad}: ") and line.count("broken.svg") == 1, line


def test_svg_input_renders_through_render_svg(tmp_path):
    from bezraster import svg
    src = write(tmp_path, "icon.svg", '<svg xmlns="http://www.w3.org/2000/svg" width="8" '
                                      'height="6"><rect width="8" height="6" fill="#0f0"/></svg>')
    out = tmp_path / "icon.png"
    result = invoke("render", src, "-o", out, "--scale", "2", "--jobs", "1")
    assert result.exit_code == 0, result.output
    expected = svg.render_svg(str(src), scale=2).to_array()
    assert np.array_equal(np.asarray(Image.open(out)), expected)
    assert expected.shape == (12, 16, 4)


# ------------------------------------------------------- workers and Ctrl-C
def _die_on(name_part):
    real = batch._render

    def render(job, options):
        if name_part in job.name:
            os._exit(3)  # a worker dying mid-render (a crash, the OOM killer)
        return real(job, options)
    return render


def test_a_dying_worker_fails_only_its_own_input(tmp_path, monkeypatch):
    folder = tmp_path / "scenes"
    folder.mkdir()
    for name in ("a", "b", "c_dies", "d", "e"):
        write(folder, f"{name}.json", GOOD)
    monkeypatch.setattr(batch, "_render", _die_on("c_dies"))  # workers are forked: they see it
    out = tmp_path / "out"
    result = invoke("render", folder, "-o", out, "--jobs", "2")
    assert result.exit_code == 1, result.output
    assert pngs(out) == ["a.png", "b.png", "d.png", "e.png"]
    assert "c_dies.json: the worker process died" in result.output
    assert "4 rendered, 1 failed" in result.output
    assert leftovers(out) == []


def test_progress_bar_on_a_terminal_only(tmp_path):
    import io
    jobs = [batch.Job(str(write(tmp_path, f"{i}.json", GOOD)), "scene", str(tmp_path / f"{i}.png"))
            for i in range(3)]

    class Terminal(io.StringIO):
        def isatty(self):
            return True
    tty, pipe = Terminal(), io.StringIO()
    assert batch.run(jobs, batch.Options(), workers=1, err=tty).rendered == 3
    assert batch.run(jobs, batch.Options(), workers=1, err=pipe).rendered == 3
    assert "/3 [" in tty.getvalue() and "wrote" not in tty.getvalue()  # tqdm drew a bar
    import threading
    assert not [t for t in threading.enumerate() if type(t).__name__ == "TMonitor"]
    assert "/3 [" not in pipe.getvalue() and pipe.getvalue().count("wrote") == 3


def test_ctrl_c_stops_at_once_leaving_only_complete_pngs(tmp_path):
    """Interrupt a batch of slow renders: the workers are ended at once, and
    whatever was written is a whole PNG."""
    folder = tmp_path / "slow"
    folder.mkdir()
    slow = {"width": 2000, "height": 2000, "background": "white", "shapes": [
        {"path": "M 0 0 " + " ".join(f"L {(i * 7919) % 2000} {(i * 104729) % 2000}"
                                     for i in range(3000)) + " Z", "fill": "#1f77b480"}]}
    for i in range(12):  # each about 0.4 s
        write(folder, f"s{i:02}.json", slow)
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "bezraster", "render", str(folder), "-o", str(out), "--jobs", "2"],
        cwd=REPO, stderr=subprocess.PIPE, text=True, start_new_session=True,
        # a shell's background jobs ignore SIGINT, and Python keeps that: undo it
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 60
    while time.time() < deadline and not (out.exists() and pngs(out)):
        time.sleep(0.02)
    interrupted = time.perf_counter()
    os.killpg(proc.pid, signal.SIGINT)  # as Ctrl-C does: the whole process group
    _, stderr = proc.communicate(timeout=30)
    assert time.perf_counter() - interrupted < 2.0
    assert proc.returncode == 130, stderr
    assert "interrupted by SIGINT" in stderr and "Traceback" not in stderr
    written = pngs(out)
    assert 1 <= len(written) < 12
    assert f"{len(written)} rendered, 0 failed, {12 - len(written)} not rendered" in stderr
    for name in written:
        with Image.open(out / name) as image:
            image.load()  # a truncated file would raise here
            assert image.size == (2000, 2000)
    assert leftovers(out) == []


def test_an_interrupted_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "a.png"
    target.write_bytes(b"old")

    def interrupted(src, dst):
        raise KeyboardInterrupt
    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        batch.write_atomic(str(target), b"new png bytes")
    assert target.read_bytes() == b"old"
    assert leftovers(tmp_path) == []
