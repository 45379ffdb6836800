"""Print the markdown table of fuzzy_tolerance.py's rows (fuzzy-tolerance.json, fuzzy-dry.json) and fuzzy-extra.json (runs made by hand, each with its note)."""

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def table(files):
    out = ["| runway | backend | rtol | perturbation | stop time [s] | speed left [m/s] | below 40/20/10/5/2 m/s at [s] |",
           "|---|---|---|---|---|---|---|"]
    for f in files:
        for r in json.loads(Path(f).read_text()):
            stop = r.get("stopTime")
            end = r.get("end") or 120.0
            st = f"{stop:.2f}" if stop is not None and stop < end - 1e-6 else f"not stopped in {end:g} s"
            marks = " / ".join(f"{v:.2f}" if v is not None else "–" for v in (r.get("v") or {}).values())
            out.append(f"| {r['runway']} | {r['backend']} | {r['rtol']:g} | {r['perturbation'] or '–'} | {st} | "
                       f"{r.get('vFinal', 0.0):.2f} | {marks} |")
    return "\n".join(out)


if __name__ == "__main__":
    print(table(sys.argv[1:] or [HERE / "fuzzy-tolerance.json", HERE / "fuzzy-extra.json", HERE / "fuzzy-dry.json"]))
