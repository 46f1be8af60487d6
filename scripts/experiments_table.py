"""Turns the EXPERIMENT lines of the tests' output into EXPERIMENTS.md (see scripts/experiments)."""

import datetime
import re
import sys

# The order: circuits first, then the protocols, then portability and embedding.
GROUPS = ["align", "push-track", "graze", "2Mθ", "SPR", "2M ", "ASYNC-ONLINE", "Pusher/Steerer",
          "portability", "embedding"]


def group(name):
    for i, g in enumerate(GROUPS):
        if name.startswith(g):
            return i
    return len(GROUPS)


def cell(text):
    """A table cell: a | inside it (as in |θ|) would end the cell."""
    return text.replace("|", "\\|")


def main(log_path, commit):
    rows, failed = [], []
    with open(log_path, encoding="utf-8", errors="replace") as log:
        for line in log:
            line = line.rstrip("\n")
            if line.startswith("EXPERIMENT\t"):
                _, name, trials, ok, figure, claim = line.split("\t", 5)
                rows.append((name, int(trials), int(ok), figure, claim))
            m = re.match(r"test (\S+) \.\.\. FAILED", line)
            if m:
                failed.append(m.group(1))
    rows.sort(key=lambda r: (group(r[0]), r[0]))
    today = datetime.date.today().isoformat()
    out = [
        "# Experiments",
        "",
        f"Produced by `scripts/experiments` on {today} at commit {commit}: it runs the",
        "experiment tests (`cargo test -p mobot-circuits --tests` and the embedding example's test)",
        "and collects the line each prints. Every row is seeded, so a rerun on the same commit gives",
        "the same counts. Rerun: `scripts/experiments` (about 30 minutes on two cores). It runs every",
        "seed (`MOBOT_EXPERIMENTS=full`); `scripts/test` runs the longest sweeps on a seeded subset",
        "(the first seeds) under the same assertions.",
        "",
        "| experiment | trials | successes | rate | the figure that matters | the report's claim |",
        "|---|---|---|---|---|---|",
    ]
    for name, trials, ok, figure, claim in rows:
        rate = f"{100 * ok / trials:.0f} %" if trials else "–"
        out.append(f"| {cell(name)} | {trials} | {ok} | {rate} | {cell(figure)} | {cell(claim)} |")
    out.append("")
    if failed:
        out.append("Tests that failed in this run: " + ", ".join(f"`{t}`" for t in failed) + ".")
    else:
        out.append("Every experiment test passed in this run.")
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
