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
3. One story per prediction, on a pr1 run (scenarios/default.yaml) and a pr2
   run (scenarios/examples/tour-improvement.yaml): the Gantt chart's
   predicted robot row (the bars the page drew, which it lists in the
   canvas's data-bars) has the leg table's legs with the table's predicted
   begin and end to the displayed precision, each leg's predicted planning
   ends by its predicted begin, every bar carries its leg number (drawn on
   every bar wide enough to hold it), and pr2's up-front legs are a row of
   their own. The header gives the 90% interval of a trace that records it
   (plan.prediction_interval), to one decimal as `run --json` has it, and the
   map file of a trace header that names it (`map`).
4. A 512 x 512 map world (Moving AI 32room_000, three deliveries, a profile
   written in the scenario: no calibration) opens with the whole map in view
   and "follow the robot" off, and its header says there is no interval.
5. `courier view A.jsonl B.jsonl`: one page with both runs (two maps, two
   Gantt charts, two leg tables) on one time axis.
6. `courier compare --html C`: the page's script has filled the summary table
   (one row per scheduler) and merged identical schedulers into one series.

Exit status 77 (CTest's SKIP) with a clear message when Chromium is absent
(tools/setup installs it); 1 then under COURIER_REQUIRE_ALL=1, as tools/test
runs it, where no skip passes. With --screenshot OUT.png the screenshot is kept
there (tools/reproduce-results writes docs/results/viewer.png so).

Usage: viewer_test.py COURIER SOURCE_DIR [--screenshot OUT.png]
"""
import html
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


def element(dom, ident):
    """The text of the element with id `ident` in a dumped DOM (no nested tags), or None."""
    m = re.search(r'id="%s"[^>]*>([^<]*)<' % re.escape(ident), dom)
    return html.unescape(m.group(1)) if m else None


def text_of(dom, ident):
    """All the text inside the element with id `ident` (nested tags dropped)."""
    m = re.search(r'<(\w+)[^>]*id="%s"[^>]*>' % re.escape(ident), dom)
    if not m:
        return None
    depth, at, tag = 1, m.end(), m.group(1)
    pattern = re.compile(r"<(/?)%s\b[^>]*>" % tag)
    while depth:
        n = pattern.search(dom, at)
        if not n:
            return None
        depth += -1 if n.group(1) else 1
        at = n.end()
    return html.unescape(re.sub(r"<[^>]*>", "", dom[m.end():n.start()]))


def attribute(dom, ident, name):
    m = re.search(r'<[^>]*id="%s"[^>]*>' % re.escape(ident), dom)
    a = m and re.search(r'\b%s="([^"]*)"' % re.escape(name), m.group(0))
    return html.unescape(a.group(1)) if a else None


def table_rows(dom, ident):
    """The cells of each body row of the table with id `ident`."""
    body = dom.split('id="%s"' % ident, 1)[1].split("<tbody>", 1)[1].split("</tbody>", 1)[0]
    return [[html.unescape(c) for c in re.findall(r"<td[^>]*>([^<]*)</td>", row)]
            for row in re.findall(r"<tr[^>]*>(.*?)</tr>", body)]


def check_story(dom, suffix, story, failures, what):
    """The predicted robot row of the Gantt chart is the leg table's prediction; every bar labelled."""
    bars = json.loads(attribute(dom, "gantt" + suffix, "data-bars") or "[]")
    rows = table_rows(dom, "legs" + suffix)
    if not bars or not rows:
        failures.append("%s: no Gantt bars (%d) or no leg table rows (%d)" % (what, len(bars), len(rows)))
        return
    travel = [(str(b["leg"]), b["begin"], b["end"]) for b in bars
              if b["row"] == "robot, " + story and b["kind"] == "travel"]
    table = [(r[0], r[8], r[9]) for r in rows]
    if travel != table:
        failures.append("%s: the Gantt's 'robot, %s' row %s is not the leg table's prediction %s"
                        % (what, story, travel, table))
    planning = {b["leg"]: float(b["end"]) for b in bars
                if b["row"] == "processor, " + story and b["kind"] == "path"}
    if sorted(planning) != list(range(1, len(rows) + 1)):
        failures.append("%s: the predicted processor row plans legs %s" % (what, sorted(planning)))
    for leg, begin, _ in table:
        if planning.get(int(leg), 0) > float(begin) + 0.01:
            failures.append("%s: leg %s's predicted planning ends at %.2f, after its predicted begin %s"
                            % (what, leg, planning[int(leg)], begin))
    unlabelled = [b for b in bars if not b["label"]]
    hidden = [b for b in bars if not b["shown"] and b["px"] >= 16]
    if unlabelled or hidden:
        failures.append("%s: bars without a leg label %s, labels not drawn on bars of 16 px or more %s"
                        % (what, unlabelled[:3], hidden[:3]))


def with_interval(trace, interval, out, map_file=None):
    """The trace with plan.prediction_interval in its header (as `run --json` has it), and `map`."""
    with open(trace) as f:
        lines = f.read().splitlines()
    header = json.loads(lines[0])
    header["plan"]["prediction_interval"] = interval
    if map_file:
        header["map"] = map_file
    with open(out, "w") as f:
        f.write("\n".join([json.dumps(header)] + lines[1:]) + "\n")


def shown_cell(dom):
    m = re.search(r'id="robot-cell"[^>]*>([^<]*)<', dom)
    return m.group(1) if m else None


def main():
    if len(sys.argv) not in (3, 5):
        sys.exit(__doc__)
    courier, source = sys.argv[1], os.path.abspath(sys.argv[2])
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

        # 3. One story per prediction, pr1 and pr2; the interval in the header.
        cases = (("pr1", os.path.join(source, "scenarios/default.yaml"), "up front"),
                 ("pr2", os.path.join(source, "scenarios/examples/tour-improvement.yaml"), "after improvement"))
        traces = {}
        for name, scenario, story in cases:
            trace_file = os.path.join(work, name + ".jsonl")
            run = subprocess.run([courier, "run", scenario, "--json", "--trace", trace_file],
                                 check=True, capture_output=True, text=True)
            interval = json.loads(run.stdout)["prediction_interval"]
            traces[name] = os.path.join(work, name + "-interval.jsonl")
            with_interval(trace_file, interval, traces[name], "maps/%s.map" % name)
            view = os.path.join(work, name + ".html")
            subprocess.run([courier, "view", traces[name], "--out", view], check=True, capture_output=True)
            dom = browse(browser, work, "file://" + view, "--dump-dom")
            check_story(dom, "", story, failures, name)
            want = "(90%%: %.1f-%.1f)" % tuple(interval)
            if element(dom, "interval") != want:
                failures.append("%s: the header's interval reads %r, not %r" % (name, element(dom, "interval"), want))
            if "world from maps/%s.map," % name not in (element(dom, "subtitle") or ""):
                failures.append("%s: the header does not name the map file: %r" % (name, element(dom, "subtitle")))
            if name == "pr2":
                bars = json.loads(attribute(dom, "gantt", "data-bars"))
                upfront = [b for b in bars if b["row"] == "robot, up front" and b["kind"] == "travel"]
                if len(upfront) != 12:
                    failures.append("pr2: %d up-front legs in a row of their own, not 12" % len(upfront))
                if "after tour improvement" not in (text_of(dom, "prediction") or ""):
                    failures.append("pr2: the header does not give the prediction after tour improvement")

        # 4. A 512-wide map opens whole, not followed; no interval for a profile written in the scenario.
        rooms = os.path.join(work, "rooms.yaml")
        with open(rooms, "w") as f:
            f.write("world: {map: %s}\ndeliveries: 3\nseed: 2\n"
                    "profile: {speed: 1.0, a: 1.044, b: 2.93, tau_pt: 0.942}\n"
                    % os.path.join(source, "tests/data/movingai/room/32room_000.map"))
        rooms_page = os.path.join(work, "rooms.html")
        subprocess.run([courier, "run", rooms, "--html", rooms_page], check=True, capture_output=True)
        dom = browse(browser, work, "file://" + rooms_page, "--dump-dom", "--window-size=1280,1000")
        if attribute(dom, "map", "data-whole") != "true" or attribute(dom, "map", "data-follow") != "false":
            failures.append("512-wide map on open: whole in view %s, follow %s"
                            % (attribute(dom, "map", "data-whole"), attribute(dom, "map", "data-follow")))
        if not (element(dom, "interval") or "").startswith("(no interval"):
            failures.append("inline profile: the header's interval reads %r" % element(dom, "interval"))

        # 5. Two runs on one page.
        both = os.path.join(work, "both.html")
        subprocess.run([courier, "view", traces["pr1"], traces["pr2"], "--out", both], check=True,
                       capture_output=True)
        dom = browse(browser, work, "file://" + both, "--dump-dom")
        check_story(dom, "", "up front", failures, "two runs, the first")
        check_story(dom, "-2", "after improvement", failures, "two runs, the second")
        for ident in ("map", "map-2", "subtitle-2"):
            if 'id="%s"' % ident not in dom:
                failures.append("two runs: no #%s" % ident)
        if 'data-ready="1"' not in dom:
            failures.append("two runs: the page's script did not finish")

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
