"""tools/plot and tools/validate follow the command line's rules for bad input: one line on
stderr, exit 2, nothing on stdout and nothing written; tools/plot checks its outputs before
it reads any input."""
import json
import os
import subprocess
import sys

import pytest

from conftest import ROOT

PLOT = os.path.join(ROOT, "tools", "plot")
VALIDATE = os.path.join(ROOT, "tools", "validate")
MINIMAL = os.path.join(ROOT, "docs", "examples", "minimal.json")


def tool(path, *args):
    return subprocess.run([sys.executable, path, *map(str, args)], capture_output=True, text=True)


def refused(r, *fragments):
    assert r.returncode == 2, r.stderr
    assert r.stdout == ""
    assert len(r.stderr.splitlines()) == 1, r.stderr
    for f in fragments:
        assert f in r.stderr, r.stderr
    return r.stderr


def campaign_dir(tmp_path, summary_text):
    d = tmp_path / "campaign"
    d.mkdir()
    (d / "summary.json").write_text(summary_text)
    (d / "results.csv").write_text("run,error,a,m\n0,,1,2\n")
    return d


GOOD_SUMMARY = {"campaign": "c", "finished": 1, "sweep": ["a"],
                "points": [{"values": {"a": 1}, "metrics": {"m": {"mean": 2.0, "ci95": [1.0, 3.0],
                                                                  "interval": "student_t"}}}]}


def files_in(d):
    return sorted(p.name for p in d.iterdir())


def test_a_truncated_campaign_summary_is_one_line(tmp_path):
    d = campaign_dir(tmp_path, json.dumps(GOOD_SUMMARY)[:40])
    refused(tool(PLOT, "campaign", d, "--x", "a", "--y", "m"), f"tools/plot: {d}/summary.json: line 1 column")
    assert files_in(d) == ["results.csv", "summary.json"]


def test_an_unwritable_output_is_found_before_any_input_is_read(tmp_path):
    d = campaign_dir(tmp_path, "{")  # would be refused too, but only after the output
    refused(tool(PLOT, "campaign", d, "--x", "a", "--y", "m", "-o", "/nonexistent/dir/x"),
            "tools/plot: -o /nonexistent/dir/x: no directory /nonexistent/dir")
    run = tmp_path / "run"
    run.mkdir()  # no summary.json, no samples.csv
    refused(tool(PLOT, "run", run, "-o", tmp_path / "missing" / "fig"), "-o ", "no directory")
    (tmp_path / "taken.png").mkdir()
    refused(tool(PLOT, "run", run, "-o", tmp_path / "taken"), "taken.png is a directory")


def test_files_of_the_right_syntax_but_another_shape_are_one_line(tmp_path):
    d = campaign_dir(tmp_path, "[]")
    refused(tool(PLOT, "campaign", d, "--x", "a", "--y", "m"), "not the summary of rescue campaign run")
    shaped = dict(GOOD_SUMMARY, points=[{"values": {"a": 1}, "metrics": {"m": 5}}])
    (d / "summary.json").write_text(json.dumps(shaped))
    refused(tool(PLOT, "campaign", d, "--x", "a", "--y", "m"), f"tools/plot: {d}: not the files of rescue campaign run")
    (d / "summary.json").write_text(json.dumps(GOOD_SUMMARY))
    r = tool(PLOT, "campaign", d, "--x", "a", "--y", "m")
    assert r.returncode == 0, r.stderr  # the good one draws


def test_run_files_with_a_bad_row_or_line_are_named_there(tmp_path):
    d = tmp_path / "run"
    d.mkdir()
    (d / "summary.json").write_text(json.dumps({"agents": 1, "dimension": 1, "dos_windows": []}))
    (d / "samples.csv").write_text("t,p0,v0\n0,1,0\n0.1,x,0\n")
    refused(tool(PLOT, "run", d), "samples.csv: row 3: 'x' is not a number")
    (d / "samples.csv").write_text("t,p0,v0\n0,1,0\n0.1,1,0\n")
    (d / "trace.jsonl").write_text('{"t": 0, "type": "dos_start"}\n{"t": 0.1, "ty\n')
    refused(tool(PLOT, "run", d), "trace.jsonl: line 2: not JSON")
    assert files_in(d) == ["samples.csv", "summary.json", "trace.jsonl"]


def test_argument_mistakes_are_one_line():
    refused(tool(PLOT, "campaign", ".", "--x", "a", "--bogus"), "tools/plot: unrecognized arguments: --bogus")
    refused(tool(PLOT, "run", ".", "--at", "nan"), "--at")


jsonschema = pytest.importorskip("jsonschema")


def test_validate_reads_every_file_before_it_prints(tmp_path):
    bad = tmp_path / "truncated.json"
    bad.write_text('{"name": ')
    refused(tool(VALIDATE, MINIMAL, bad), f"tools/validate: {bad}: cannot read as JSON")
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 3000 + "]" * 3000)
    refused(tool(VALIDATE, deep), "cannot read as JSON")
    refused(tool(VALIDATE), "tools/validate: expected FILE")


def test_validate_names_nesting_past_the_loaders_depth(tmp_path):
    d = json.load(open(MINIMAL))
    value = inner = []
    for _ in range(100):
        inner.append([])
        inner = inner[0]
    d["description"] = value
    f = tmp_path / "deep.json"
    f.write_text(json.dumps(d))
    r = tool(VALIDATE, f)
    assert r.returncode == 1
    assert r.stdout == f"{f}: description{'[0]' * 64}: nesting deeper than 64 levels\n"
