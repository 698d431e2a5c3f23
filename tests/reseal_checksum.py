#!/usr/bin/env python3
"""Makes a crafted file's checksums match its content, so that it reaches the checks behind them (tests, the hostile
run): an agent, committee or checkpoint gets its last line 'checksum fnv1a-64 H' rewritten to the FNV-1a 64 of the
bytes before it; a sweep records file of format 3 (journal or shard part) gets every row's check field rewritten to
the FNV-1a 64 of its plan line and the row before the check (docs/cluster.md)."""
import sys


def fnv1a64(data: bytes) -> str:
    h = 0xCBF29CE484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def reseal_records(lines: list) -> list:
    plan = lines[1]
    out = lines[:4]
    for line in lines[4:]:
        row = line[: line.rfind(b",")] if b"," in line else line
        out.append(row + b"," + fnv1a64(plan + b"\n" + row).encode())
    return out


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: reseal_checksum.py FILE", file=sys.stderr)
        return 2
    path = sys.argv[1]
    data = open(path, "rb").read()
    if data.startswith(b"# brio sweep records 3\n"):
        lines = data.split(b"\n")
        tail = lines.pop() if lines[-1] == b"" else None
        lines = reseal_records(lines)
        open(path, "wb").write(b"\n".join(lines) + (b"\n" if tail is not None else b""))
        return 0
    body_end = data.rstrip(b"\n").rfind(b"\n") + 1
    if not data[body_end:].startswith(b"checksum fnv1a-64 "):
        print(f"{path}: neither a records file of format 3 nor a file with a 'checksum fnv1a-64' line", file=sys.stderr)
        return 2
    body = data[:body_end]
    open(path, "wb").write(body + b"checksum fnv1a-64 " + fnv1a64(body).encode() + b"\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
