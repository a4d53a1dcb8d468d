"""qemu's logs as counts and traces: run a guest program (qemu-user, or
qemu-system with its options) with every translated block and each
execution of one logged (-d in_asm,exec,nochain; nochain so that no
execution goes unlogged), and give the blocks executed, in order. Shared by
tools/xfastpow/count_insns.py, tools/bench/cross_counts.py (instructions per
block) and tools/xfastpow/table1.py (the instruction words themselves)."""
import os
import re
import subprocess
import tempfile


def executed_trace(qemu_command, check=True, timeout=None):
    """Runs `qemu_command` (qemu, its options, the program and its
    arguments) and returns the finished process (returncode, stdout,
    stderr) and, for every block executed in order, (its pc, the list of
    its (pc, instruction word or None) as qemu translated it)."""
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "qemu.log")
        qemu, rest = qemu_command[0], qemu_command[1:]
        run = subprocess.run([qemu, "-d", "in_asm,exec,nochain", "-D", log, *rest],
                             check=check, capture_output=True, text=True, timeout=timeout)
        blocks = {}  # TB start pc -> [(pc, word)] of the guest instructions in it
        executed = []
        current = None
        with open(log, errors="replace") as f:
            for line in f:
                if line.startswith("IN:"):
                    current = None
                    continue
                m = re.match(r"^0x([0-9a-f]+):\s+(?:([0-9a-f]{4,8})\s)?", line)
                if m:
                    pc = int(m.group(1), 16)
                    if current is None:
                        current = pc
                        blocks[current] = []
                    blocks[current].append((pc, int(m.group(2), 16) if m.group(2) else None))
                    continue
                if line.startswith("Trace "):
                    current = None
                    m = re.search(r"\[[0-9a-f]+/([0-9a-f]+)/", line)
                    if m:
                        pc = int(m.group(1), 16)
                        executed.append((pc, blocks.get(pc, [])))
                elif not line.strip() or line.startswith("-"):
                    current = None
    return run, executed


def executed_blocks(qemu_command):
    """The program's standard output and a list of (pc, instructions) for
    every block executed, in order (a failing run raises)."""
    run, executed = executed_trace(qemu_command)
    return run.stdout, [(pc, len(insns)) for pc, insns in executed]
