#!/usr/bin/env python3
"""The replay page and the comparison page in a real browser (Debian's headless Chromium).

1. `courier run scenarios/default.yaml --trace T --html P`; Chromium opens P
   with the address fragment #scrub=SECONDS, which the page handles by moving
   its time scrubber there (an `input` event, as a drag would); the robot cell
   the page then shows (#robot-cell in the dumped DOM) must be the trace's at
   that time (the cell of the last record at or before it), at a time between
   two events and at the very time of a move; the current event's box
   (#current-event) shows its numbers to 3 decimals at most.
2. A screenshot of P at that time is not blank: it has the picture's colours,
   the robot's red, the blocked cells' grey and the planned moves' blue among
   them (the PNG is decoded here with zlib).
3. `courier compare --html C`: the page's script has filled the summary table
   (one row per scheduler) and merged identical schedulers into one series.

Exit status 77 (CTest's SKIP) with a clear message when Chromium is absent
(tools/setup installs it); 1 then under COURIER_REQUIRE_ALL=1, as tools/test
runs it, where no skip passes. With --screenshot OUT.png the screenshot is kept
there (tools/reproduce-results writes docs/results/viewer.png so).

Usage: viewer_test.py COURIER SOURCE_DIR [--screenshot OUT.png]
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def browse(browser, work, url, *args):
    """Runs headless Chromium on `url` with no network and a fresh profile; returns stdout."""
    profile = tempfile.mkdtemp(dir=work)
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--disable-extensions", "--disable-default-apps", "--no-first-run", "--no-pings",
               "--disable-domain-reliability", "--disable-breakpad",
               "--host-resolver-rules=MAP * ~NOTFOUND",  # nothing resolves: nothing is fetched
               "--user-data-dir=" + profile, *args, url]
    done = subprocess.run(command, capture_output=True, text=True, timeout=180)
    if done.returncode != 0:
        raise RuntimeError("chromium failed (%d): %s" % (done.returncode, done.stderr[-2000:]))
    return done.stdout


def png_pixels(path):
    """(width, height, list of (r, g, b)) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    at, idat, width = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), "expected 8-bit RGB(A), got %d/%d" % (depth, colour)
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    pixels, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        pixels.extend(tuple(line[i:i + 3]) for i in range(0, stride, channels))
        previous = line
    return width, height, pixels


def shown_cell(dom):
    m = re.search(r'id="robot-cell"[^>]*>([^<]*)<', dom)
    return m.group(1) if m else None


def main():
    if len(sys.argv) not in (3, 5):
        sys.exit(__doc__)
    courier, source = sys.argv[1], sys.argv[2]
    keep = sys.argv[4] if len(sys.argv) == 5 and sys.argv[3] == "--screenshot" else None
    browser = chromium()
    if not browser:
        why = "Chromium is not installed (apt-get install chromium; tools/setup installs it)"
        if os.environ.get("COURIER_REQUIRE_ALL") == "1":
            print("FAIL: " + why + "; COURIER_REQUIRE_ALL=1 (tools/test) counts no skip as a pass")
            return 1
        print("SKIP: " + why)
        return SKIP
    failures = []
    with tempfile.TemporaryDirectory() as work:
        trace, page = os.path.join(work, "run.jsonl"), os.path.join(work, "run.html")
        subprocess.run([courier, "run", os.path.join(source, "scenarios/default.yaml"), "--trace",
                        trace, "--html", page], check=True, capture_output=True)
        with open(trace) as f:
            records = [json.loads(line) for line in f][1:]

        def trace_cell(t):
            cell = None
            for r in records:
                if r["time"] <= t:
                    cell = r["robot"]
            return "%d,%d" % tuple(cell)

        moves = [r for r in records if r["kind"] == "move"]
        middle = moves[len(moves) // 2]
        after = next(r for r in records if r["time"] > middle["time"])
        between = (middle["time"] + after["time"]) / 2
        # A record with a number of many digits in the trace (52.31000000000001, say),
        # the last at its time, so that the event box shows it.
        def many_digits(r):
            return any(isinstance(v, float) and len(repr(v).split(".")[-1]) > 3 for v in r.values())
        last_at_time = [r for i, r in enumerate(records)
                        if i + 1 == len(records) or records[i + 1]["time"] > r["time"]]
        digits = next(r for r in last_at_time if many_digits(r))
        for t in (between, moves[len(moves) // 3]["time"], digits["time"]):
            dom = browse(browser, work, "file://%s#scrub=%r" % (page, t), "--dump-dom")
            got, want = shown_cell(dom), trace_cell(t)
            if got != want:
                failures.append("at t=%r the page shows the robot at %s, the trace has %s" % (t, got, want))
            if 'data-ready="1"' not in dom:
                failures.append("the page's script did not finish (no data-ready)")
            subtitle = re.search(r'id="subtitle"[^>]*>([^<]*)<', dom)
            if not subtitle or "scheduler pr1, profile built-in," not in subtitle.group(1):
                failures.append("the header does not name the profile: %s" % (subtitle and subtitle.group(1)))
            box = re.search(r'id="current-event"[^>]*>([^<]*)<', dom)
            long_numbers = re.findall(r"\d+\.\d{4,}", box.group(1)) if box else []
            if not box or "time: " not in box.group(1) or long_numbers:
                failures.append("the event box at t=%r prints %s" % (t, long_numbers or box and box.group(1)))

        shot = os.path.join(work, "shot.png")
        browse(browser, work, "file://%s#t=%r" % (page, between), "--screenshot=" + shot,
               "--window-size=1280,1100", "--hide-scrollbars")
        width, height, pixels = png_pixels(shot)
        colours = {}
        for p in pixels:
            colours[p] = colours.get(p, 0) + 1
        top = max(colours.values()) / len(pixels)
        if (width, height) != (1280, 1100):
            failures.append("screenshot is %dx%d, not 1280x1100" % (width, height))
        if len(colours) < 16 or top > 0.97:
            failures.append("blank screenshot: %d colours, the commonest %.1f%%" % (len(colours), 100 * top))
        for name, rgb in (("robot", (224, 36, 94)), ("blocked cell", (60, 64, 72)),
                          ("planned move", (31, 119, 180))):
            if colours.get(rgb, 0) < 10:
                failures.append("no %s drawn (colour %s: %d pixels)" % (name, rgb, colours.get(rgb, 0)))
        if keep:
            shutil.copyfile(shot, keep)

        compare = os.path.join(work, "compare.html")
        subprocess.run([courier, "compare", "--trials", "4", "--schedulers", "plan-first,greedy,pr1",
                        "--no-progress", "--html", compare], check=True, capture_output=True)
        dom = browse(browser, work, "file://" + compare, "--dump-dom")
        rows = re.findall(r"<tr><td class=\"l\">([^<]*)</td>", dom.split('id="summary"')[1].split("</table>")[0])
        if rows != ["plan-first", "greedy", "pr1"]:
            failures.append("compare page's summary rows: %s" % rows)
        if "plan-first = greedy" not in dom:
            failures.append("compare page did not merge plan-first and greedy, which coincide")

    for f in failures:
        print("FAIL:", f)
    if failures:
        return 1
    print("ok: the page shows the trace's robot cell at t=%r and a non-blank picture (%d colours); "
          "the comparison page lists every scheduler" % (between, len(colours)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
