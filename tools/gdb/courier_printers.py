"""gdb pretty-printers for courier's kernel, world and schedules.

Loaded by tools/gdb/courier.gdb (see tools/gdb/README.md), or by hand:
    (gdb) source tools/gdb/courier_printers.py
Registered on the program's objfile, so they take precedence over libstdc++'s
printers for std::vector<courier::Cell> (a path). `p/r VALUE` prints the raw
structure. Numbers print in Python's shortest round-trip form, as in
`courier run --trace` (so 12.5 reads 12.5, and an integer time reads 40.0).
"""

import gdb
import gdb.printing


def _num(value):
    return repr(float(value))


def _vector_items(vec):
    """The elements of a libstdc++ std::vector, without calling the inferior."""
    impl = vec["_M_impl"]
    start, finish = impl["_M_start"], impl["_M_finish"]
    n = int(finish - start) if int(start) else 0
    return [(start + i).dereference() for i in range(n)]


def _string(value):
    """A libstdc++ std::string's text."""
    try:
        data = value["_M_dataplus"]["_M_p"]
        return data.string(length=int(value["_M_string_length"]))
    except gdb.error:
        return str(value)


def _optional(value):
    """The contained value of a libstdc++ std::optional, or None."""
    payload = value["_M_payload"]
    if not bool(payload["_M_engaged"]):
        return None
    return payload["_M_payload"]["_M_value"]


def _cap():
    """gdb's `set print elements` limit (None: unlimited)."""
    try:
        limit = gdb.parameter("print elements")
    except gdb.error:
        return 200
    return None if limit in (None, 0) else int(limit)


_kind_names = {}


def _kind(kind):
    """A kernel event kind; named after courier::EventKind when it exists."""
    k = int(kind)
    if not _kind_names:
        try:
            for field in gdb.lookup_type("courier::EventKind").fields():
                _kind_names[int(field.enumval)] = field.name.split("::")[-1]
        except gdb.error:
            _kind_names[None] = None
    name = _kind_names.get(k)
    return "%d (%s)" % (k, name) if name else str(k)


def cell_text(cell):
    return "(%d, %d)" % (int(cell["x"]), int(cell["y"]))


class CellPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        return cell_text(self.value)


class PathPrinter:
    """std::vector<courier::Cell>: `path of N cells: (x, y) (x, y) ...`."""

    def __init__(self, value):
        self.value = value

    def to_string(self):
        cells = _vector_items(self.value)
        cap = _cap()
        shown = cells if cap is None else cells[:cap]
        text = "path of %d cells" % len(cells)
        if shown:
            text += ": " + " ".join(cell_text(c) for c in shown)
        if len(shown) < len(cells):
            text += " ...(%d more)" % (len(cells) - len(shown))
        return text


class EventIdPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        return "#%d" % int(self.value["value"])


class EventKeyPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        return "t=%s kind=%s id=#%d" % (_num(v["time"]), _kind(v["kind"]), int(v["id"]["value"]))


class EventRecordPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        return "event %d: t=%s kind=%s id=#%d" % (
            int(v["number"]), _num(v["time"]), _kind(v["kind"]), int(v["id"]["value"]))


class SimulationPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        text = "Simulation: now=%s executed=%d pending=%d" % (
            _num(v["now_"]), int(v["executed_"]), int(v["queue_"]["live_"]))
        if bool(v["dispatching_"]):
            text += " (dispatching)"
        return text


# TraceEvent's payload alternatives (sim/trace_event.hpp), by variant index.
_PAYLOAD_KINDS = ("slice_end", "slice_end", "depart", "move")


class TraceEventPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        index = int(v["payload"]["_M_index"])
        kind = _PAYLOAD_KINDS[index] if index < len(_PAYLOAD_KINDS) else "?"
        return 'event %d: t=%s %s leg %d robot %s "%s"' % (
            int(v["number"]), _num(v["time"]), kind, int(v["leg"]), cell_text(v["cell"]),
            _string(v["detail"]))


def _scheduler(id_value):
    """A SchedulerId (scheduling/scheduler_id.hpp) as the table names it: the
    built-in rows' enumerators with '-' for '_'; a registered row by number."""
    text = str(id_value).split("::")[-1]
    if text.lstrip("-").isdigit() or "(" in text:
        return "scheduler #%d" % int(id_value)
    return text.replace("_", "-")


def _allotment(seconds):
    x = float(seconds)
    return "until complete" if x == float("inf") else _num(x)


class LegAllotmentPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        text = "deliberation=%s predicted [%s, %s]" % (
            _allotment(v["deliberation"]), _num(v["predicted_begin"]), _num(v["predicted_end"]))
        if bool(v["after_arrival"]):
            text += " after arrival"
        return text


class LegRecordPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        state = "finished" if bool(v["finished"]) else "started" if bool(v["started"]) else "waiting"
        return ("leg %s -> %s d=%d allotment %s/%s deliberation [%s, %s] expansions=%d %s, "
                "cells planned=%d fallback=%d, predicted [%s, %s] simulated [%s, %s] %s") % (
            cell_text(v["from"]), cell_text(v["to"]), int(v["distance"]),
            _allotment(v["scheduled_allotment"]), _allotment(v["allotted"]),
            _num(v["deliberation_start"]), _num(v["deliberation_end"]), int(v["expansions"]),
            "complete" if bool(v["path_complete"]) else "partial",
            int(v["planned_cells"]), int(v["fallback_cells"]),
            _num(v["predicted_begin"]), _num(v["predicted_end"]),
            _num(v["begin"]), _num(v["end"]), state)


class DeliberationPlanPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        return "%s: %d legs, tour improvement %s (prefix %d), predicted completion %s" % (
            _scheduler(v["scheduler"]), len(_vector_items(v["legs"])), _num(v["tour_improvement"]),
            int(v["prefix"]), _num(v["predicted_completion"]))

    def children(self):
        yield "legs", self.value["legs"]


class LegPlanPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        text = "d=%s deliberation=%s [%s, %s]" % (
            _num(v["distance"]), _num(v["deliberation"]), _num(v["begin"]), _num(v["end"]))
        if bool(v["expected"]):
            text += " expected"
        return text


class SlicePrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        kind = str(v["kind"]).split("::")[-1]
        what = "path for legs[%d]" % int(v["leg"]) if kind == "path" else kind
        return "%s [%s, %s]" % (what, _num(v["start"]), _num(v["end"]))


class SchedulePrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        return "%s: %d legs, %d slices, tour improvement %s (prefix %d), predicted completion %s" % (
            _scheduler(v["scheduler"]), len(_vector_items(v["legs"])),
            len(_vector_items(v["processor"])), _num(v["tour_improvement"]), int(v["prefix"]),
            _num(v["predicted_completion"]))

    def children(self):
        yield "legs", self.value["legs"]
        yield "processor", self.value["processor"]


class ExecutionPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        return "Execution: t=%s leg %d of %d, robot %s, delivered %d, %d violations" % (
            _num(v["sim_"]["now_"]), int(v["leg_"]), len(_vector_items(v["order_"])),
            cell_text(v["robot_"]["position_"]), int(v["delivered_"]),
            len(_vector_items(v["violations_"])))

    def children(self):
        for name in ("robot_", "leg_", "moving_", "sim_", "processor_", "legs_", "plan_",
                     "order_", "violations_"):
            yield name, self.value[name]


class RobotMotionPrinter:
    """sim/robot_motion.hpp: where the robot stands, its goal, and how far
    along the planned path of the leg under way it is."""

    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        return "robot %s -> %s, cell %d of the planned path's %d" % (
            cell_text(v["position_"]), cell_text(v["goal_"]), int(v["path_index_"]),
            len(_vector_items(v["path_"])))

    def children(self):
        yield "path_", self.value["path_"]


class DebugContextPrinter:
    def __init__(self, value):
        self.value = value

    def to_string(self):
        v = self.value
        entry = v["entry"]
        text = str(entry.dereference()) if int(entry) else "no event"
        nxt = _optional(v["next"])
        return text + "; next: " + (str(nxt) if nxt is not None else "none")

    def children(self):
        for name in ("entry", "execution", "schedule"):
            yield name, self.value[name]


def build_pretty_printer():
    pp = gdb.printing.RegexpCollectionPrettyPrinter("courier")
    pp.add_printer("Cell", "^courier::Cell$", CellPrinter)
    pp.add_printer("path", "^std::vector<courier::Cell, std::allocator<courier::Cell> ?>$",
                   PathPrinter)
    pp.add_printer("EventId", "^courier::EventId$", EventIdPrinter)
    pp.add_printer("EventKey", "^courier::EventKey$", EventKeyPrinter)
    pp.add_printer("EventRecord", "^courier::EventRecord$", EventRecordPrinter)
    pp.add_printer("Simulation", "^courier::Simulation$", SimulationPrinter)
    pp.add_printer("TraceEvent", "^courier::TraceEvent$", TraceEventPrinter)
    pp.add_printer("RobotMotion", "^courier::RobotMotion$", RobotMotionPrinter)
    pp.add_printer("LegAllotment", "^courier::LegAllotment$", LegAllotmentPrinter)
    pp.add_printer("LegRecord", "^courier::LegRecord$", LegRecordPrinter)
    pp.add_printer("DeliberationPlan", "^courier::DeliberationPlan$", DeliberationPlanPrinter)
    pp.add_printer("Execution", "^courier::Execution$", ExecutionPrinter)
    pp.add_printer("DebugContext", "^courier::DebugContext$", DebugContextPrinter)
    pp.add_printer("LegPlan", "^courier::scheduling::LegPlan$", LegPlanPrinter)
    pp.add_printer("Slice", "^courier::scheduling::Slice$", SlicePrinter)
    pp.add_printer("Schedule", "^courier::scheduling::Schedule$", SchedulePrinter)
    return pp


def register(objfile=None):
    """Registers the printers on `objfile` (default: the program's), ahead of
    libstdc++'s (which live on libstdc++'s objfile, searched later)."""
    if objfile is None:
        objfile = gdb.current_objfile()
    if objfile is None:
        progspace = gdb.current_progspace()
        matches = [o for o in gdb.objfiles() if o.filename == progspace.filename]
        objfile = matches[0] if matches else progspace
    gdb.printing.register_pretty_printer(objfile, build_pretty_printer(), replace=True)


if __name__ == "__main__":  # `source courier_printers.py`
    register()
