# courier's gdb setup: loads the pretty-printers (courier_printers.py, found
# in tools/gdb beside the folder of the source file that defines courier_debug_break, i.e. through the
# program's debug info) and stops at courier_debug_break, which
# `courier run ... --break-at-event N` / `--break-at-time T` calls.
# Says so plainly when the binary has no debug info, and turns on
# `set print pretty`.
# Usage: gdb -x tools/gdb/courier.gdb --args build/release/courier run SCENARIO --break-at-event 40
# See tools/gdb/README.md.
python
import os, sys, gdb

def _courier_gdb_dir():
    candidates = []
    try:
        sym = gdb.lookup_global_symbol("courier_debug_break")
        if sym is not None and sym.symtab is not None:
            # tools/runs/debug_break.cpp -> tools/gdb
            candidates.append(os.path.join(os.path.dirname(os.path.dirname(sym.symtab.fullname())), "gdb"))
    except gdb.error:
        pass
    if os.environ.get("COURIER_SOURCE_DIR"):
        candidates.append(os.path.join(os.environ["COURIER_SOURCE_DIR"], "tools", "gdb"))
    candidates.append(os.path.join(os.getcwd(), "tools", "gdb"))
    for d in candidates:
        if os.path.isfile(os.path.join(d, "courier_printers.py")):
            return d
    return None

def _courier_has_debug_info():
    try:
        return gdb.lookup_global_symbol("courier_debug_break") is not None
    except gdb.error:
        return False

if gdb.current_progspace().filename is None:
    print("courier.gdb: no program loaded: run gdb -x tools/gdb/courier.gdb --args "
          "build/release/courier run SCENARIO --break-at-event N")
elif not _courier_has_debug_info():
    print("courier.gdb: this courier binary has no debug info (symbol courier_debug_break not "
          "found): build with tools/run, or -DCMAKE_BUILD_TYPE=RelWithDebInfo or Debug; the "
          "breakpoint still stops, but nothing prints by name")

_dir = _courier_gdb_dir()
if _dir is None:
    print("courier.gdb: courier_printers.py not found (load a courier binary with debug info, "
          "or set COURIER_SOURCE_DIR)")
else:
    if _dir not in sys.path:
        sys.path.insert(0, _dir)
    import courier_printers
    courier_printers.register()
end
# Structures one field a line, not one 3,000-character line.
set print pretty on
set breakpoint pending on
break courier_debug_break
