"""docs/first-scenario.md is what running it prints. Its JSON blocks are the files of
docs/examples, and its shell blocks, run in order in one shell (in a scratch folder for
the page's /tmp/first), print what the page shows under each command.

The page's convention: in a block without a language, a line "$ COMMAND" is a command and
the lines under it, up to the next command, what it printed: its stdout, then its stderr
(with a pipe or a file, not a terminal: no progress bar). A line "..." there stands for
any number of lines (the page cuts a long output). Everything else is compared exactly, numbers as printed, but for what
differs on every run or machine: wall-clock times and the campaign's default jobs (the
cores), which both sides have replaced by a placeholder."""
import difflib
import json
import os
import re
import subprocess

from conftest import CLI, ROOT

PAGE = os.path.join(ROOT, "docs", "first-scenario.md")
EXAMPLES = os.path.join(ROOT, "docs", "examples")
VARYING = [  # (what, its pattern, the placeholder)
    ("a run's or campaign's wall time", re.compile(r'"wall_time_s":[0-9.e+-]+'), '"wall_time_s":WALL'),
    ("the campaign's default jobs: the cores", re.compile(r'"jobs":\d+'), '"jobs":CORES'),
    ("the campaign's progress line's time", re.compile(r"in this session in [0-9.]+ s"), "in this session in WALL s"),
    ("results.csv's wall_time_s column", re.compile(r"^(\d+,\d+,\d+,\d+,.*,)[0-9.e+-]+$", re.M), r"\1WALL"),
]


def blocks(text):
    """[(language, [lines])] of the page's fenced blocks."""
    out, current = [], None
    for line in text.splitlines():
        if line.startswith("```"):
            if current is None:
                current = (line[3:].strip(), [])
            else:
                out.append(current)
                current = None
        elif current is not None:
            current[1].append(line)
    return out


def commands(text):
    """[(command, [expected lines])] of the shell blocks, in order."""
    out = []
    for language, lines in blocks(text):
        if language:
            continue
        for line in lines:
            if line.startswith("$ "):
                out.append((line[2:], []))
            elif out:
                out[-1][1].append(line)
    return out


def normalised(text):
    for _, pattern, placeholder in VARYING:
        text = pattern.sub(placeholder, text)
    return text


def matches(expected, printed):
    """Whether the printed lines are the expected ones, "..." standing for any lines."""
    pattern = "".join(r"(?:.*\n)*?" if line == "..." else re.escape(line) + r"\n" for line in expected)
    return re.fullmatch(pattern, printed) is not None


def test_the_json_blocks_are_the_example_files():
    json_blocks = ["\n".join(lines) for language, lines in blocks(open(PAGE, encoding="utf-8").read())
                   if language == "json"]
    campaign = [b for b in json_blocks if b.lstrip().startswith("{")]
    parts = [b for b in json_blocks if not b.lstrip().startswith("{")]
    assert json.loads("{" + "\n".join(parts) + "}") == json.load(open(os.path.join(EXAMPLES, "first.json")))
    assert [json.loads(b) for b in campaign] == [json.load(open(os.path.join(EXAMPLES, "first_campaign.json")))]


def test_every_command_prints_what_the_page_shows(tmp_path):
    page = commands(open(PAGE, encoding="utf-8").read())
    assert len(page) > 10
    scratch = tmp_path / "first"
    scratch.mkdir()
    for name in ("first.json", "first_campaign.json"):  # the files section 1 and 5 write
        (scratch / name).write_text(open(os.path.join(EXAMPLES, name), encoding="utf-8").read())
    printed = tmp_path / "printed"
    printed.mkdir()
    script = [f'rescue() {{ "{CLI}" "$@"; }}', f"cd '{ROOT}'"]  # this build's rescue, whatever PATH says
    for k, (command, _) in enumerate(page):
        script += ["{ " + command.replace("/tmp/first", str(scratch)), f"}} > {printed}/{k}.out 2> {printed}/{k}.err",
                   f"echo $? > {printed}/{k}.status"]
    subprocess.run(["bash", "-c", "\n".join(script)], timeout=600, check=True)
    wrong = []
    for k, (command, expected) in enumerate(page):
        output = "".join((printed / f"{k}.{part}").read_text() for part in ("out", "err"))
        status = (printed / f"{k}.status").read_text().strip()
        assert status == "0", f"$ {command}: exit status {status}:\n{output}"
        got = normalised(output)
        want = [normalised(line) for line in expected]
        if not matches(want, got):
            diff = "\n".join(difflib.unified_diff(want, got.splitlines(), "the page", "printed", lineterm=""))
            wrong.append(f"$ {command}\n{diff}")
    assert not wrong, "\n\n".join(wrong)
