#!/usr/bin/python3
"""sinew test on passing, failing, erroring and hanging suites: exit status, TAP (read by the small
TAP parser below) and JUnit XML (read by xml.etree), the harness found without a path, -j, and
--against gs where Ghostscript is installed.  Usage: test_runner_check.py SINEW FIXTURES"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

sinew, fixtures = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


def parse_tap(text):
    """Test points as dicts (ok, number, description, directive, yaml) and the plan's count."""
    points, plan, lines = [], None, text.splitlines()
    check(lines and lines[0] == "TAP version 13", "TAP starts with its version line")
    i = 1
    while i < len(lines):
        line = lines[i]
        i += 1
        m = re.match(r"^(not ok|ok) (\d+) - (.*?)(?: # (TODO|SKIP)\b.*)?$", line)
        if m:
            point = {"ok": m[1] == "ok", "number": int(m[2]), "description": m[3], "directive": m[4], "yaml": {}}
            if i < len(lines) and lines[i] == "  ---":
                i += 1
                while lines[i] != "  ...":
                    key, _, value = lines[i].strip().partition(": ")
                    point["yaml"][key] = value.strip('"')
                    i += 1
                i += 1
            points.append(point)
        elif re.match(r"^1\.\.\d+$", line):
            plan = int(line[3:])
        else:
            check(False, "TAP line understood: " + line)
    check(plan == len(points), "the plan counts the test points")
    check([p["number"] for p in points] == list(range(1, len(points) + 1)), "test points numbered in order")
    return points


def run(*args, cwd=fixtures):
    result = subprocess.run([sinew, "test", *args], cwd=cwd, capture_output=True, text=True, timeout=120)
    return result.returncode, parse_tap(result.stdout), result.stderr


def junit(path):
    root = ElementTree.parse(path).getroot()
    check(root.tag == "testsuites", "JUnit root is testsuites")
    return root


status, points, _ = run("passing.ps")
check(status == 0, "a passing suite exits 0")
check(len(points) == 4 and all(p["ok"] for p in points), "a passing suite's four tests are ok")
check(points[0]["description"] == "passing.ps:2: add", "a test point says file:line: name")

out = tempfile.mkdtemp()
status, points, stderr = run("failing.ps", "--junit", os.path.join(out, "f.xml"))
check(status == 1, "a failing suite exits 1")
failed = [p for p in points if not p["ok"]]
check([p["description"] for p in failed] == ["failing.ps:3: wrong sum", "failing.ps:5: wrong error"],
      "the failing tests are named with their lines")
check(failed[0]["yaml"] == {"file": "failing.ps", "line": "3", "expected": "4", "actual": "3"},
      "a failure gives expected and actual values")
check(failed[1]["yaml"]["expected"] == "raised /rangecheck" and failed[1]["yaml"]["actual"] == "raised /typecheck",
      "an expect-error failure gives both errors")
suite = junit(os.path.join(out, "f.xml")).find("testsuite")
check(suite.get("tests") == "4" and suite.get("failures") == "2", "JUnit counts the failures")
cases = suite.findall("testcase")
check([c.get("line") for c in cases] == ["2", "3", "4", "5"], "JUnit testcases carry their lines")
check(cases[1].find("failure").get("message") == "expected 4, actual 3", "JUnit failure message")

status, points, _ = run("erroring.ps", "hanging.ps", "--timeout", "2", "--junit", os.path.join(out, "e.xml"))
check(status == 1, "an erroring suite exits 1")
check([p["ok"] for p in points] == [True, False, True, False], "each unfinished file is one failing point")
check("did not finish" in points[1]["description"] and "undefined" in points[1]["yaml"]["message"],
      "an unfinished file says what stopped it")
check("timed out" in points[3]["yaml"]["message"], "a hanging file is stopped at the time limit")
root = junit(os.path.join(out, "e.xml"))
check(root.get("errors") == "2" and len(root.findall("testsuite/testcase/error")) == 2, "JUnit errors")

# A folder, four files at once, reported in the order of the files; the harness found by sinew
# from another folder with no path given.
status, points, _ = run("-j4", fixtures, "--timeout", "2", cwd=out)
files = [re.sub(r"[:(].*", "", p["description"]).strip() for p in points]
check(files == sorted(files), "a folder's files are reported in order with -j4")
check(status == 1 and len(points) == 4 + 4 + 2 + 2 + 2, "a folder runs every .ps file in it")

gs = shutil.which("gs")
if gs:
    status, points, _ = run("--against", "gs", "disagreeing.ps")
    check(status == 1 and [p["ok"] for p in points] == [True, False], "--against gs fails where they disagree")
    check("gs fails" in points[1]["yaml"].get("note", ""), "the disagreement says what gs did")
    status, points, _ = run("--against", "gs", "passing.ps")
    check(status == 0, "--against gs passes where they agree")
    # The harness under gs directly: a failing file ends with status 1 and no error report.
    harness = os.path.join(os.path.dirname(sinew), "..", "share", "sinew", "harness.ps")
    result = subprocess.run([gs, "-q", "-dNODISPLAY", "-dBATCH", "-dNOPAUSE", "-dNOSAFER", harness, "failing.ps"],
                            cwd=fixtures, capture_output=True, text=True)
    check(result.returncode == 1 and "Operand stack" not in result.stdout + result.stderr,
          "the harness under gs fails without an error report")
    check("FAIL: wrong sum: expected 4, actual 3" in result.stdout, "the harness under gs names the failure")

missing = subprocess.run([sinew, "test", "no-such-file.ps"], capture_output=True, text=True)
check(missing.returncode == 2 and "no-such-file.ps" in missing.stderr, "a missing test file is a usage error")
shutil.rmtree(out)
sys.exit(1 if failures else 0)
