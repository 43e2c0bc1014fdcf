"""Location decodes per second from Python: ridx.decode_many (n × 25 bytes →
numpy structured array, every Location field) beside a pure-Python Remote ID
decoder from PyPI and ridx.decode (one dict per message), in the same run.

    python python/benchmarks/location_decode_throughput.py [--messages N] [--rounds R]

The pure-Python decoder is `homewatch.remoteid.parse_message` (PyPI package
`homewatch`, MIT; its `remoteid.py` is the one pure-Python ASTM F3411 parser
on PyPI; `pip install --no-deps homewatch`). It reads six Location fields to a
dict per message; ridx reads all sixteen. It is skipped, and said so, when
not installed.

Each figure is the best of R rounds (the machine's speed swings); every
round decodes the same messages: 4096 distinct Locations (varied values,
built with ridx.encode) repeated to N.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import ridx


def locations(distinct: int) -> bytes:
    base = ridx.decode("12" + "00" * 24)
    rng = np.random.default_rng(1)
    out = []
    for i in range(distinct):
        out.append(ridx.encode({
            **base,
            "status": "airborne",
            "direction": float(rng.integers(0, 360)),
            "speed_horizontal": float(rng.integers(0, 200)) * 0.25,
            "speed_vertical": float(rng.integers(-100, 100)) * 0.5,
            "latitude": round(float(rng.uniform(-89, 89)), 7),
            "longitude": round(float(rng.uniform(-179, 179)), 7),
            "altitude_baro": float(rng.integers(0, 2000)) * 0.5,
            "altitude_geo": float(rng.integers(0, 2000)) * 0.5,
            "height": float(rng.integers(0, 800)) * 0.5,
            "timestamp": float(rng.integers(0, 36000)) * 0.1,
            "horiz_accuracy": int(rng.integers(0, 13)),
            "vert_accuracy": int(rng.integers(0, 7)),
        }))
    return b"".join(out)


def best_rate(work, count: int, rounds: int) -> float:
    best = float("inf")
    for _ in range(rounds):
        start = time.perf_counter()
        work()
        best = min(best, time.perf_counter() - start)
    return count / best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--messages", type=int, default=2_000_000)
    parser.add_argument("--rounds", type=int, default=7)
    args = parser.parse_args()

    distinct = locations(4096)
    data = (distinct * (args.messages // 4096 + 1))[: args.messages * 25]
    array = np.frombuffer(data, dtype=np.uint8).reshape(-1, 25)
    n = len(array)
    print(f"{n} Location messages, best of {args.rounds} rounds")

    rows = ridx.decode_many(array)
    assert rows["decoded"].all()

    rate = best_rate(lambda: ridx.decode_many(array), n, args.rounds)
    print(f"ridx.decode_many(uint8 array (n, 25))  {rate / 1e6:8.2f} M Locations/s  (all 16 fields, numpy records)")
    rate = best_rate(lambda: ridx.decode_many(data), n, args.rounds)
    print(f"ridx.decode_many(bytes)                {rate / 1e6:8.2f} M Locations/s")
    rate = best_rate(lambda: ridx.decode_many(data, out=rows), n, args.rounds)
    print(f"ridx.decode_many(bytes, out=rows)      {rate / 1e6:8.2f} M Locations/s  (into the records of a previous call)")
    chunk = 65536
    chunks = [data[i : i + chunk * 25] for i in range(0, len(data), chunk * 25)]
    reused = ridx.decode_many(chunks[0])

    def stream():
        for c in chunks:
            ridx.decode_many(c, out=reused) if len(c) == chunk * 25 else ridx.decode_many(c)

    rate = best_rate(stream, n, args.rounds)
    print(f"ridx.decode_many, 64 Ki chunks, out=   {rate / 1e6:8.2f} M Locations/s  (a receiver's loop: one records buffer)")

    few = [bytes(array[i]) for i in range(min(n, 100_000))]
    rate = best_rate(lambda: [ridx.decode(m) for m in few], len(few), max(1, args.rounds // 2))
    print(f"ridx.decode(bytes), one dict each      {rate / 1e6:8.3f} M Locations/s  (the `ridx decode` JSON)")

    try:
        from homewatch.remoteid import parse_message
    except ImportError:
        print("homewatch.remoteid (pure Python)       NOT RUN: pip install --no-deps homewatch")
        return
    rate = best_rate(lambda: [parse_message(m) for m in few], len(few), max(1, args.rounds // 2))
    print(f"homewatch.remoteid.parse_message       {rate / 1e6:8.3f} M Locations/s  (pure Python, 6 fields, dict each)")


if __name__ == "__main__":
    main()
