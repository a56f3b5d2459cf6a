"""The six-task evaluation's results (``six_tasks.run_evaluation``): ``results.csv``,
``results.md`` laid out like the paper's Table III, and plots.

Aggregation works on the evaluation's rows (one dict per trial, ``six_tasks.ROW_FIELDS``):

* **Suc.**: the share of trials that succeeded (lift 10 cm, hold 2 s, under 2 cm of slip in
  the hand, no damage; DESIGN.md "Evaluation"), in percent;
* **Inten.**: the mean intent rating, 1 + 4 × the share of the hand's contacts on the part the
  prompt meant (``contact_parts.intent_rating``: this project's stand-in on the paper's 1–5
  scale for its GPT-4o / expert rating), over every trial, failed ones included;
* the **average** over tasks is the mean of the per-task numbers, as in the paper.

A trial that ended in an error counts as a failure with the lowest rating; ``results.md`` says
how many there were. Rows read back from ``results.csv`` (strings) aggregate the same.
"""

import csv
from collections import Counter
from collections.abc import Iterable, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from omnidex_drake.evaluation.six_tasks import ROW_FIELDS, VARIANT_LABELS, VARIANTS  # noqa: E402
from omnidex_drake.generation.intent import TASK_DESCRIPTIONS, TASKS  # noqa: E402

TASK_TITLES = {
    "semantic": "Semantic",
    "region_point": "Region/point",
    "clutter": "Clutter",
    "handover": "Handover",
    "one_shot": "One-shot",
    "fragile": "Fragile",
}
"""Short column titles of the six tasks."""


def _flag(value) -> bool:
    if isinstance(value, str):
        return value.strip().lower() in ("true", "1", "yes")
    return bool(value)


def _number(value, default: float = 0.0) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return default


def _ordered(values: Iterable[str], order: Sequence[str]) -> list[str]:
    present = list(dict.fromkeys(values))
    return [v for v in order if v in present] + sorted(v for v in present if v not in order)


def cell_stats(rows: Sequence[dict]) -> dict:
    """{n, successes, success_pct, intent, errors} of a group of rows (``success_pct`` and
    ``intent`` None for an empty group)."""
    n = len(rows)
    successes = sum(_flag(r["success"]) for r in rows)
    return {
        "n": n,
        "successes": successes,
        "success_pct": 100.0 * successes / n if n else None,
        "intent": float(np.mean([_number(r["intent_rating"], 1.0) for r in rows])) if n else None,
        "errors": sum(bool(r.get("error")) for r in rows),
    }


def aggregate(rows: Sequence[dict], *, by: Sequence[str]) -> dict[tuple, dict]:
    """``cell_stats`` per distinct value of the columns ``by`` (a tuple key, in first-seen
    order)."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(str(r[k]) for k in by), []).append(r)
    return {k: cell_stats(v) for k, v in groups.items()}


def _hands_variants(rows: Sequence[dict]) -> list[tuple[str, str]]:
    hands = list(dict.fromkeys(str(r["hand"]) for r in rows))
    variants = _ordered((str(r["variant"]) for r in rows), VARIANTS)
    present = {(str(r["hand"]), str(r["variant"])) for r in rows}
    return [(h, v) for h in hands for v in variants if (h, v) in present]


def _pct(v: float | None) -> str:
    return "–" if v is None else f"{v:.1f}"


def _rating(v: float | None) -> str:
    return "–" if v is None else f"{v:.2f}"


def table_iii(rows: Sequence[dict]) -> list[str]:
    """Markdown lines of Table III's layout: a row per hand and variant, per task Suc. (%) and
    Inten. (1–5), and their averages over the tasks present."""
    tasks = _ordered((str(r["task"]) for r in rows), TASKS)
    cells = aggregate(rows, by=("hand", "variant", "task"))
    head = ["Hand", "Method"]
    for t in tasks:
        head += [f"{TASK_TITLES.get(t, t)} Suc.", f"{TASK_TITLES.get(t, t)} Inten."]
    head += ["Avg. Suc.", "Avg. Inten.", "n"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for hand, variant in _hands_variants(rows):
        out = [hand, VARIANT_LABELS.get(variant, variant)]
        sucs, intents, n = [], [], 0
        for t in tasks:
            c = cells.get((hand, variant, t))
            if c is None:
                out += ["–", "–"]
                continue
            out += [_pct(c["success_pct"]), _rating(c["intent"])]
            sucs.append(c["success_pct"])
            intents.append(c["intent"])
            n += c["n"]
        out += [_pct(float(np.mean(sucs)) if sucs else None)]
        out += [_rating(float(np.mean(intents)) if intents else None), str(n)]
        lines.append("| " + " | ".join(out) + " |")
    return lines


def category_table(rows: Sequence[dict]) -> list[str]:
    """Markdown lines: success (%) per object category (``ObjectSpec.category``), a row per
    hand and variant; each cell "percent (successes/trials)"."""
    from omnidex_drake.objects.spec import CATEGORIES

    categories = _ordered((str(r["category"]) for r in rows), CATEGORIES)
    cells = aggregate(rows, by=("hand", "variant", "category"))
    head = ["Hand", "Method", *categories]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for hand, variant in _hands_variants(rows):
        out = [hand, VARIANT_LABELS.get(variant, variant)]
        for cat in categories:
            c = cells.get((hand, variant, cat))
            out.append(
                "–" if c is None else f"{_pct(c['success_pct'])} ({c['successes']}/{c['n']})"
            )
        lines.append("| " + " | ".join(out) + " |")
    return lines


def failure_kind(failure: str) -> str:
    """A failure's kind: its text up to the first ':' or '(' ("no_grasp", "failed_dropped",
    "error")."""
    for sep in (":", " ("):
        failure = failure.split(sep)[0]
    return failure.strip() or "?"


def failure_table(rows: Sequence[dict]) -> list[str]:
    """Markdown lines: how many trials failed of each kind, per variant."""
    failed = [r for r in rows if not _flag(r["success"])]
    if not failed:
        return ["No trial failed."]
    variants = _ordered((str(r["variant"]) for r in rows), VARIANTS)
    counts = Counter((str(r["variant"]), failure_kind(str(r["failure"]))) for r in failed)
    kinds = sorted({k for _, k in counts}, key=lambda k: -sum(counts[(v, k)] for v in variants))
    head = ["Failure", *(VARIANT_LABELS.get(v, v) for v in variants)]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k in kinds:
        lines.append("| " + " | ".join([k, *(str(counts[(v, k)]) for v in variants)]) + " |")
    damaged = Counter(str(r["variant"]) for r in rows if _flag(r.get("damage")))
    if damaged:  # a crushed object fails whatever the sequencer's verdict was
        lines.append(
            "| (damaged: over the fragility limit) | "
            + " | ".join(str(damaged[v]) for v in variants)
            + " |"
        )
    return lines


def trial_table(rows: Sequence[dict]) -> list[str]:
    """Markdown lines: every trial, one line each (id, success, intent, failure)."""
    lines = [
        "| Trial | Prompt | Suc. | Inten. | Lift (cm) | Failure |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        failure = str(r["error"] or r["failure"]).replace("|", "/")
        if _flag(r.get("damage")):
            failure = f"damage; {failure}"
        if len(failure) > 110:
            failure = failure[:107] + "..."
        lift = _number(r.get("lift_height_m"), 0.0)
        lines.append(
            f"| {r['id']} | {r['prompt']} | {'yes' if _flag(r['success']) else 'no'} | "
            f"{_number(r['intent_rating'], 1.0):.2f} | {100 * lift:.1f} | "
            f"{'' if _flag(r['success']) else failure} |"
        )
    return lines


def results_markdown(*, rows: Sequence[dict], title: str = "", notes: Sequence[str] = ()) -> str:
    """``results.md``: Table III's layout, success per category, failures and every trial."""
    errors = sum(bool(r.get("error")) for r in rows)
    lines = [f"# {title or 'OmniDexGrasp six-task evaluation'}", ""]
    lines += [f"- {n}" for n in notes]
    lines += [
        f"- {len(rows)} trials, {sum(_flag(r['success']) for r in rows)} successes, "
        f"{errors} ended in an error (counted as failures, rating 1).",
        "- Suc.: % of trials that lifted the object 10 cm and held it 2 s (< 2 cm slip in the "
        "hand, no damage). Inten.: 1 + 4 × the share of the hand's contacts on the part the "
        "prompt meant (this project's stand-in for the paper's 1–5 GPT-4o rating), every "
        "trial counted. Avg.: the mean over the tasks.",
        "",
        "## Six tasks (Table III)",
        "",
        *table_iii(rows),
        "",
        "Tasks: "
        + "; ".join(TASK_DESCRIPTIONS[t] for t in _ordered((str(r["task"]) for r in rows), TASKS))
        + ".",
        "",
        "## Success per object category (%)",
        "",
        *category_table(rows),
        "",
        "## Failures",
        "",
        *failure_table(rows),
        "",
        "## Trials",
        "",
        *trial_table(rows),
        "",
    ]
    return "\n".join(lines)


def write_csv(*, rows: Sequence[dict], path: Path) -> Path:
    """Writes one row per trial (the columns of the first row)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fields = list(ROW_FIELDS)
    for r in rows:
        fields += [k for k in r if k not in fields]
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for r in rows:
            writer.writerow({k: r.get(k, "") for k in fields})
    return path


def read_csv(path: Path) -> list[dict]:
    """The rows of a ``results.csv`` (values as strings)."""
    with Path(path).open(newline="") as f:
        return list(csv.DictReader(f))


def plot_by_task(*, rows: Sequence[dict], path: Path, metric: str = "success") -> Path:
    """Grouped bars, one panel per hand: per task, each variant's success (%) or intent rating
    (``metric`` "success" or "intent")."""
    if metric not in ("success", "intent"):
        raise ValueError(f"metric must be 'success' or 'intent', got {metric!r}")
    tasks = _ordered((str(r["task"]) for r in rows), TASKS)
    hands = list(dict.fromkeys(str(r["hand"]) for r in rows))
    variants = _ordered((str(r["variant"]) for r in rows), VARIANTS)
    cells = aggregate(rows, by=("hand", "variant", "task"))
    fig, axes = plt.subplots(
        1, len(hands), figsize=(max(6.0, 1.2 * len(tasks) + 2) * len(hands), 4.2), squeeze=False
    )
    width = 0.8 / max(1, len(variants))
    x = np.arange(len(tasks))
    for ax, hand in zip(axes[0], hands, strict=True):
        for i, v in enumerate(variants):
            values = []
            for t in tasks:
                c = cells.get((hand, v, t))
                key = "success_pct" if metric == "success" else "intent"
                values.append(np.nan if c is None else c[key])
            ax.bar(
                x + (i - (len(variants) - 1) / 2) * width,
                values,
                width,
                label=VARIANT_LABELS.get(v, v),
            )
        ax.set_xticks(x, [TASK_TITLES.get(t, t) for t in tasks], rotation=20)
        ax.set_title(f"{hand} hand")
        if metric == "success":
            ax.set_ylim(0, 105)
            ax.set_ylabel("success (%)")
        else:
            ax.set_ylim(0, 5.2)
            ax.set_ylabel("intent rating (1–5)")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def write_results(*, rows: Sequence[dict], out_dir: Path, config=None, wall_s: float = 0.0) -> dict:
    """Writes ``results.csv``, ``results.md``, ``success_by_task.png`` and
    ``intent_by_task.png`` into ``out_dir``; returns their paths by name."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    notes = []
    if config is not None:
        h = config.hallucination
        notes.append(
            f"Hands {', '.join(config.hands[:1] if config.quick else config.hands)}; variants "
            f"{', '.join(config.variants)}; {config.trials} repetition(s) per trial, seed "
            f"{config.seed}{'; quick subset' if config.quick else ''}."
        )
        notes.append(
            "Generator hallucination "
            + (
                f"on in every variant (up to {100 * h.max_shift_m:g} cm, {h.max_yaw_deg:g}°)"
                if h.enabled
                else "off"
            )
            + f"; depth noise × {config.depth_noise_scale:g}."
        )
        notes.append(
            f"Rehearsals: up to {config.rehearsals} grasps per trial simulated on the believed "
            "scene before one runs (evaluation/rehearsal.py); "
            + (
                "a force-aware one that dropped or slipped"
                + (
                    f" (or held with {100 * config.firmer_slip_margin_m:g} cm of slip)"
                    if config.firmer_slip_margin_m
                    else ""
                )
                + " repeated at "
                + ", ".join(f"{f:g}x" for f in config.firmer_factors)
                + " the target force's safety factor."
                if config.firmer_factors
                else "none repeated with a firmer target force."
            )
            if config.rehearsals
            else "Rehearsals off (the paper's method: the first ranked grasp IK accepts runs)."
        )
    if wall_s:
        notes.append(f"Wall time {wall_s / 60:.1f} min.")
    files = {
        "csv": write_csv(rows=rows, path=out_dir / "results.csv"),
        "markdown": out_dir / "results.md",
        "success_plot": plot_by_task(rows=rows, path=out_dir / "success_by_task.png"),
        "intent_plot": plot_by_task(
            rows=rows, path=out_dir / "intent_by_task.png", metric="intent"
        ),
    }
    files["markdown"].write_text(results_markdown(rows=rows, notes=notes))
    return files
