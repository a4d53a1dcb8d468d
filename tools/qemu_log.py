"""qemu-user's logs as counts: run a guest program with every translated
block and each execution of one logged (-d in_asm,exec,nochain; nochain so
that no execution goes unlogged), and give each executed block's start and
its number of guest instructions. Shared by tools/xfastpow/count_insns.py
and tools/bench/cross_counts.py."""
import os
import re
import subprocess
import tempfile


def executed_blocks(qemu_command):
    """Runs `qemu_command` (qemu, its options, the program and its
    arguments) and returns the program's standard output and a list of
    (pc, instructions) for every block executed, in order."""
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "qemu.log")
        qemu, rest = qemu_command[0], qemu_command[1:]
        run = subprocess.run([qemu, "-d", "in_asm,exec,nochain", "-D", log, *rest],
                             check=True, capture_output=True, text=True)
        block_size = {}  # TB start pc -> guest instructions in it
        executed = []
        current = None
        with open(log, errors="replace") as f:
            for line in f:
                if line.startswith("IN:"):
                    current = None
                    continue
                m = re.match(r"^0x([0-9a-f]+):\s", line)
                if m:
                    pc = int(m.group(1), 16)
                    if current is None:
                        current = pc
                        block_size[current] = 0
                    block_size[current] += 1
                    continue
                if line.startswith("Trace "):
                    current = None
                    m = re.search(r"\[[0-9a-f]+/([0-9a-f]+)/", line)
                    if m:
                        pc = int(m.group(1), 16)
                        executed.append((pc, block_size.get(pc, 0)))
                elif not line.strip() or line.startswith("-"):
                    current = None
    return run.stdout, executed
