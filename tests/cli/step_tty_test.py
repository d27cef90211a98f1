#!/usr/bin/env python3
"""`courier step` on a terminal: a pseudo-terminal drives the real binary.

Checks what only a terminal gets: the prompt, line editing with history
(the Up arrow recalls the last command instead of printing `[A`), Enter
alone repeats the last command, and a bad command prints one error line
while the session goes on (status 0 at `quit`).

Usage: step_tty_test.py COURIER SCENARIO
"""
import os
import pty
import re
import select
import subprocess
import sys
import termios
import time

EVENT = re.compile(r"^\s*(\d+)\s+[0-9.]+\s+(slice_end|depart|move)\s+leg", re.M)


def main():
    courier, scenario = sys.argv[1], sys.argv[2]
    master, slave = pty.openpty()
    env = dict(os.environ, TERM="xterm")
    proc = subprocess.Popen([courier, "step", scenario], stdin=slave, stdout=slave,
                            stderr=slave, env=env, close_fds=True)
    os.close(slave)
    output = b""

    def wait_for(done, timeout=30.0):
        """Reads the terminal until done(output) holds; False at end of output."""
        nonlocal output
        deadline = time.monotonic() + timeout
        while not done(output):
            left = deadline - time.monotonic()
            if left <= 0:
                fail("timed out; the terminal shows the output below")
            ready, _, _ = select.select([master], [], [], left)
            if ready:
                try:
                    chunk = os.read(master, 4096)
                except OSError:  # the child closed the terminal
                    return False
                if not chunk:
                    return False
                output += chunk
        return True

    def fail(why):
        print("FAIL:", why)
        print("--- terminal output:")
        print(output.decode(errors="replace"))
        proc.kill()
        sys.exit(1)

    def line_editing():
        """Whether libedit has the terminal: canonical mode and echo off.

        Keys typed while the terminal is still cooked (between a prompt and
        libedit taking the terminal, or while a command runs) are echoed by
        the kernel itself, `^[[A` for the Up arrow; a real user cannot type
        that fast, so the test waits as a user would."""
        lflag = termios.tcgetattr(master)[3]  # the slave's modes, read through the master
        return not (lflag & termios.ICANON) and not (lflag & termios.ECHO)

    def prompt(count):
        """Waits for the count-th prompt and for libedit to read the keys."""
        wait_for(lambda out: out.count(b"(courier) ") >= count)
        deadline = time.monotonic() + 30.0
        while not line_editing():
            if time.monotonic() > deadline:
                fail("the terminal never left canonical mode at the prompt")
            time.sleep(0.01)

    def send(keys):
        """Types `keys` and waits for the next prompt."""
        seen = output.count(b"(courier) ")
        os.write(master, keys)
        prompt(seen + 1)

    prompt(1)
    send(b"step\r")       # event 1
    send(b"\r")           # Enter repeats: event 2
    send(b"\x1b[A\r")     # Up recalls "step": event 3
    send(b"bogus\r")      # one error line, the session goes on
    send(b"step 2\r")     # events 4, 5
    os.write(master, b"quit\r")
    try:
        status = proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        fail("courier step did not exit at quit")
    try:
        while True:
            ready, _, _ = select.select([master], [], [], 0.2)
            if not ready:
                break
            chunk = os.read(master, 4096)
            if not chunk:
                break
            output += chunk
    except OSError:
        pass

    text = output.decode(errors="replace").replace("\r\n", "\n")
    numbers = [int(m.group(1)) for m in EVENT.finditer(text)]
    if status != 0:
        fail("exit status %d, expected 0" % status)
    if numbers != [1, 2, 3, 4, 5]:
        fail("event numbers %s, expected [1, 2, 3, 4, 5]" % numbers)
    if "[A" in text.replace("\x1b[A", ""):
        fail("the Up arrow was taken as text")
    if "error: unknown command 'bogus'" not in text:
        fail("no error line for 'bogus'")
    print("ok: prompt, history, Enter repeats, errors go on")


if __name__ == "__main__":
    main()
