"""A capture as a table of aircraft, and a track on a plot, notebook style.

    python python/examples/capture_to_dataframe.py [capture.pcap]

Without an argument it reads tests/data/spoof/honest_wifi_beacon.pcap. Shows
the aircraft as a pandas DataFrame when pandas is installed (as plain lines
otherwise), and plots the first aircraft's track with matplotlib when it is
installed (saved as capture_track.png; skipped otherwise).
"""

from __future__ import annotations

import sys
from pathlib import Path

import ridx

ROOT = Path(__file__).resolve().parents[2]
path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "tests" / "data" / "spoof" / "honest_wifi_beacon.pcap"

# %% Every Remote ID frame, lazily; the tracker files them per aircraft and judges them.
tracker = ridx.Tracker(policy="conservative")
track: dict[int, list[tuple[float, float]]] = {}
capture = ridx.read_capture(path)
for frame in capture:
    aircraft = tracker.receive(frame)
    messages = frame["message"].get("messages", [frame["message"]])
    for m in messages:
        if aircraft is not None and m.get("message_type") == "location":
            track.setdefault(aircraft, []).append((m["longitude"], m["latitude"]))
print(f"{path.name}: {capture.stats['remote_id']} Remote ID frames, {len(tracker)} aircraft")

# %% The aircraft as a table.
rows = [
    {
        "aircraft": a["aircraft"],
        "uas_id": ", ".join(b["uas_id"] for b in a["basic_ids"]) or None,
        "latitude": (a["position"] or {}).get("latitude"),
        "longitude": (a["position"] or {}).get("longitude"),
        "locations": a["counts"]["location"],
        "interval_ms": a["intervals_ms"]["location"],
        "verdict": a["trust"]["verdict"],
        "reasons": ", ".join(a["trust"]["reasons"]) or None,
    }
    for a in tracker.aircraft()
]
try:
    import pandas as pd

    print(pd.DataFrame(rows).to_string(index=False))
except ImportError:
    print("(pandas is not installed: the rows as they are)")
    for row in rows:
        print(row)

# %% A track, if matplotlib is there.
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no plot")
else:
    if track:
        aircraft, points = max(track.items(), key=lambda item: len(item[1]))
        xs, ys = zip(*points)
        fig, ax = plt.subplots()
        ax.plot(xs, ys, marker=".")
        ax.set_xlabel("longitude (°)")
        ax.set_ylabel("latitude (°)")
        ax.set_title(f"aircraft {aircraft}: {len(points)} Locations")
        out = Path("capture_track.png")
        fig.savefig(out)
        print(f"track plotted in {out}")
