"""The reproduction report as markdown and html."""

from __future__ import annotations

import html
import re


def _provenance_line(p: dict | None) -> list[str]:
    if not p:
        return []
    dirty = " with uncommitted changes" if p.get("dirty") else ""
    files = ", ".join(p.get("config_file") or []) or "config"
    return [f"Provenance: springflow {p.get('springflow_version')}, commit "
            f"{(p.get('commit') or 'unknown')[:12]}{dirty}; {files} (hash "
            f"{p.get('config_hash')}); LAMMPS {p.get('lammps_version')}; {p.get('date')}.", ""]


def _count(d: dict | None) -> str:
    d = d or {}
    return (f"{d.get('agrees', 0)} agree, {d.get('disagrees', 0)} disagree, "
            f"{d.get('inconclusive', 0)} inconclusive")


def kinds_line(rep: dict) -> list[str]:
    k = rep.get("counts_by_kind")
    if not k:
        return []
    ph = k["physics"]
    ind = k.get("physics_independent")
    dep = "" if ind is None else (
        f" ({ind.get('agrees', 0)} of the agreements and {ind.get('disagrees', 0)} of the "
        "disagreements independent: the others reuse another claim's measurement)")
    return [f"Physics claims: {_count(ph)}, {ph.get('not measured', 0)} not measured{dep}. "
            f"Counted apart: identities of the construction {_count(k['identity'])}; "
            "convergence checks (values a stop criterion or tolerance of the workflow "
            f"fixes) {_count(k.get('convergence'))}; bounds a theorem guarantees for any "
            f"network {_count(k.get('bound'))}.", ""]


def _replica_line(rep: dict) -> list[str]:
    r = rep.get("replicas")
    if not r:
        return []
    parts = [f"{name} {v['min']}" + (f"–{v['max']}" if v["max"] != v["min"] else "")
             for name, v in r.items()]
    return ["Replicas per run behind the statistical claims: " + ", ".join(parts) + ".", ""]


def _replicas_cell(c: dict) -> str:
    r = c.get("replicas")
    if not r:
        return "–"
    text = f"{r['min']}" if r["min"] == r["max"] else f"{r['min']}–{r['max']}"
    return text + (" (few)" if c.get("few_replicas") else "")


def summary(rep: dict) -> list[str]:
    """The report in plain words, first: which physics claims reproduce, which do not and
    by how much, and under which of their readings, if any, they do."""
    claims = rep["claims"]
    phys = [c for c in claims if c.get("kind", "physics") == "physics"]
    agree = [c["id"] for c in phys if c["verdict"] == "agrees"]
    lines = ["## Summary", "",
             f"Of {len(phys)} physics claims, {len(agree)} reproduce under the primary "
             f"reading: {', '.join(agree) or 'none'}.", ""]
    bad = [c for c in phys if c["verdict"] == "disagrees"]
    if bad:
        lines += ["Do not reproduce under the primary reading:", ""]
        for c in bad:
            other = [r for r in (c.get("readings_agreeing") or []) if
                     not r.startswith("primary")]
            alt = (f" Agrees under {len(other)} other reading(s), e.g. \"{other[0]}\"."
                   if other else " No listed reading agrees.")
            few = (f" Its product's runs have as few as {c['replicas']['min']} replicas."
                   if c.get("few_replicas") else "")
            dep = f" Reuses {', '.join(c['depends_on'])}." if c.get("depends_on") else ""
            lines.append(f"- **{c['id']}** ({c['claim']}): {c['reason']}.{alt}{few}{dep}")
        lines.append("")
    open_ = [c for c in phys if c["verdict"] == "inconclusive"]
    if open_:
        lines += ["Inconclusive (the measurement's 95% interval straddles the paper's band: "
                  "neither agreement nor disagreement is shown):", ""]
        lines += [f"- **{c['id']}** ({c['claim']}): {c['reason']}." for c in open_]
        lines.append("")
    rest = [c["id"] for c in phys if c["verdict"] in ("not measured", "not comparable")]
    if rest:
        lines += [f"Not measured or not comparable: {', '.join(rest)}.", ""]
    return lines


def to_markdown(rep: dict) -> str:
    lines = ["# Reproduction report", "",
             "Each quantitative claim of *Geometry and dynamics of spring networks of spherical "
             "topology* beside what this workflow measures. Verdicts are equivalence tests "
             "computed from the product JSONs (springflow/report/): a claim agrees when the "
             "95% interval of its measurement (measured +- 2 uncertainties; a percentile "
             "bootstrap's own interval, at its Monte Carlo extent, where the reading has one; "
             "the value alone where it is exact) lies inside the band the paper's words allow, "
             "disagrees when "
             "it lies outside, and is inconclusive otherwise. An uncertainty never widens a "
             "band.", "",
             f"Agrees: {rep['counts']['agrees']}, disagrees: {rep['counts']['disagrees']}, "
             f"inconclusive: {rep['counts'].get('inconclusive', 0)}, "
             f"not measured: {rep['counts']['not measured']}, not comparable: "
             f"{rep['counts'].get('not comparable', 0)}.", "",
             *kinds_line(rep), *_replica_line(rep),
             *_provenance_line(rep.get("provenance")),
             *summary(rep), *summary_figure(rep),
             "## Claim by claim", "",
             "| id | kind | section | claim | paper | measured | uncertainty | unit | verdict "
             "| replicas | reason | figure | command |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]

    lines += [_claim_row(c, rep.get("figures", "../figures")) for c in rep["claims"]]
    lines += changed_lines(rep) + reconciliation_lines(rep) + figure_lines(rep)
    lines += _readings_lines(rep)
    return "\n".join(lines) + "\n"


def _fmt(x) -> str:
    """A number to 4 significant digits; a dash for none."""
    return "–" if x is None else f"{x:.4g}"


def _unc_cell(r: dict) -> str:
    """The uncertainty, with the interval where it is the reading's own."""
    iv = r.get("interval") if r.get("own_interval") else None
    return _fmt(r["uncertainty"]) + ("" if not iv else f" (95% [{iv[0]:.4g}, {iv[1]:.4g}])")


def _cell(text) -> str:
    """Text for a markdown table cell (its pipes escaped)."""
    return str(text).replace("|", "\\|")


def _claim_row(c: dict, figures: str) -> str:
    """A claim's row of the claim-by-claim table (``figures``: where its figure is)."""
    why = c["reason"] or c["how"]
    note = f"; {c['note']}" if c["note"] else ""
    unc = _unc_cell(c) if c["uncertainty"] is not None or not c.get(
        "no_uncertainty") else _cell(f"none: {c['no_uncertainty']}")
    return (f"| {c['id']} | {c.get('kind', 'physics')} | {c['section']} | "
            f"{_cell(c['claim'])}"
            + (f" (band from the words '{_cell(c['words'])}')" if c.get("words") else "")
            + " | "
            f"{_fmt(c['paper_value'])} | {_fmt(c['measured_value'])} | "
            f"{unc} | {c.get('unit', '')} | **{c['verdict']}** | "
            f"{_replicas_cell(c)} | {_cell(why + note)} | "
            f"[{c['product']}]({figures}/{c['product']}.png) | "
            f"`{c['command']}` |")


def _readings_lines(rep: dict) -> list[str]:
    """The readings table: every reading of the claims that have more than one."""
    more = [c for c in rep["claims"] if len(c.get("readings") or []) > 1]
    if not more:
        return []
    lines = ["", "## Readings", "",
             "Where a claim can be read more than one way, or a measurement compared with "
             "more than one prediction, each reading has its own verdict (the first row "
             "of each claim is the table above).", "",
             "| id | reading | judged against | reference | measured | uncertainty | "
             "unit | verdict | reason |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in more:
        fits = c.get("readings_agreeing") or []
        lines.append(f"| {c['id']} | *{len(fits)} of {len(c['readings'])} readings agree "
                     f"with their reference* | | | | | | | |")
        for r in c["readings"]:
            lines.append(f"| {c['id']} | {_cell(r['definition'])} | {_cell(r['reference_is'])}"
                         f" | {_fmt(r['reference_value'])} | {_fmt(r['measured_value'])} | "
                         f"{_unc_cell(r)} | {r['unit']} | **{r['verdict']}** | "
                         f"{_cell(r['reason'])} |")
    return lines


def summary_figure(rep: dict) -> list[str]:
    """The summary figure (every claim against its band), with what it shows."""
    if not rep.get("summary_figure"):
        return []
    return ["## Measured against the paper", "",
            f"![every claim's measurement against the paper's band]({rep['summary_figure']})",
            "", "Each claim's measurement (marker; open: a lower bound) and 95% interval "
            "(bar) against the band the paper's words allow (grey, its edges at -1 and +1; a "
            "log band in log space, a one-sided band's open side scaled by its edge's "
            "distance from the paper's value), coloured by verdict; an arrow at the axis "
            "edge: beyond it.", ""]


def figure_lines(rep: dict) -> list[str]:
    """One section per product: its figure inline and the claims it decides."""
    made = rep.get("products") or {}
    products = [n for n in dict.fromkeys(c["product"] for c in rep["claims"]) if n in made]
    out = ["", "## Figures", "",
           "Each product's figure, with the claims judged on its numbers."]
    for name in products:
        out += ["", f"### {name}", "",
                f"![{name}]({rep.get('figures', '../figures')}/{name}.png)", ""]
        out += [f"- **{c['id']}**: {c['verdict']} ({c['claim']})" for c in rep["claims"]
                if c["product"] == name]
    return out


def changed_lines(rep: dict) -> list[str]:
    """The verdicts that differ between the primary reading and the one that was the
    primary before this round (both directions)."""
    rows = rep.get("changed_from_previous_primary")
    if rows is None:
        return []
    moved = [c for c in rep["claims"] if c.get("previous_primary")]
    out = ["", "## Verdicts changed by the paper's own primary reading", "",
           f"{len(moved)} claims now take the paper's definition and statistic as their "
           f"primary reading; {len(rows)} of them change verdict (the previous primary stays "
           "a reading)."]
    if rows:
        out += ["", "| id | previous primary | was | now |", "| --- | --- | --- | --- |"]
        out += [f"| {r['id']} | {r['previous'].replace('|', chr(92) + '|')} | {r['from']} | "
                f"**{r['to']}** |" for r in rows]
    return out


def reconciliation_lines(rep: dict) -> list[str]:
    rows = rep.get("reconciliation")
    if not rows:
        return []
    out = ["", "## Reconciliation", "",
           "Each disagreement: the readings under which the paper's number reproduces, or "
           "none, and why.", "", "| id | paper | measured | reproduces under | why |",
           "| --- | --- | --- | --- | --- |"]
    for r in rows:
        fits = "; ".join(r["reproduces_under"]) or "no reading"
        m = "–" if r["measured"] is None else f"{r['measured']:.4g}"
        out.append(f"| {r['id']} | {r['paper']:.4g} | {m} | {fits.replace('|', chr(92) + '|')} | "
                   f"{str(r['why']).replace('|', chr(92) + '|')} |")
    return out


def to_html(md_table: str) -> str:
    """The report's markdown as a standalone html page, with a navigation bar of its
    sections."""
    parts, block, items, sections = [], [], [], []
    for ln in md_table.splitlines() + [""]:
        if ln.startswith("|"):
            block.append(ln)
            continue
        if block:
            parts.append(_html_table(block))
            block = []
        if ln.startswith("- "):
            items.append(f"<li>{_inline(ln[2:])}</li>")
            continue
        if items:
            parts.append(f"<ul>{''.join(items)}</ul>")
            items = []
        if (img := re.fullmatch(r"!\[([^\]]*)\]\(([^)\s]+)\)", ln)):
            parts.append(f"<figure><img src='{html.escape(img.group(2))}' "
                         f"alt='{html.escape(img.group(1))}'></figure>")
        elif ln.startswith("### "):
            parts.append(f"<h3 id='{_slug(ln[4:])}'>{_inline(ln[4:])}</h3>")
        elif ln.startswith("## "):
            sections.append(ln[3:])
            parts.append(f"<h2 id='{_slug(ln[3:])}'>{_inline(ln[3:])}</h2>")
        elif ln.startswith("# "):
            parts.append(f"<h1>{_inline(ln[2:])}</h1>")
        elif ln:
            parts.append(f"<p>{_inline(ln)}</p>")
    nav = "".join(f"<a href='#{_slug(t)}'>{html.escape(t)}</a>" for t in sections)
    return ("<!doctype html><html><head><meta charset='utf-8'><title>Reproduction report"
            f"</title><style>{_HTML_STYLE}</style></head><body>"
            f"<nav>{nav}</nav>{''.join(parts)}</body></html>\n")


_HTML_STYLE = ("body{font-family:sans-serif;max-width:1400px;margin:auto;"
               "padding:0 1em;line-height:1.35}table{border-collapse:collapse;width:100%}"
               "td,th{border:1px solid #bbb;padding:3px 6px;font-size:13px;vertical-align:top;"
               "overflow-wrap:anywhere}th{background:#f2f2f2}td:nth-child(4){min-width:16em}"
               "td.agrees{background:#e3f4e3}td.disagrees{background:#fbe0e0}"
               "td.inconclusive{background:#fff4d6}"
               "td.not-measured,td.not-comparable{background:#eeeeee}"
               "code{font-size:11px}li{margin:.3em 0}figure{margin:1em 0}"
               "figure img{max-width:100%;height:auto}nav{position:sticky;top:0;"
               "background:#fff;padding:.4em 0;border-bottom:1px solid #ddd;font-size:13px}"
               "nav a{margin-right:1em}")


def _inline(text: str) -> str:
    """The markdown the report uses, as html: **strong**, *emphasis*, links, `code`."""
    t = html.escape(text)
    t = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", t)
    t = re.sub(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])", r"<em>\1</em>", t)
    t = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", r"<a href='\2'>\1</a>", t)
    return re.sub(r"`(.+?)`", r"<code>\1</code>", t)


def _html_table(block: list[str]) -> str:
    """A markdown table (its lines) as html; a verdict cell gets its verdict's class."""
    rows = [ln for ln in block if "---" not in ln]
    cells = [[_inline(c.strip().replace("\\|", "|"))
              for c in re.split(r"(?<!\\)\|", r.strip()[1:-1])] for r in rows]
    head = "".join(f"<th>{c}</th>" for c in cells[0])
    body = "".join("<tr>" + "".join(_td(c) for c in r) + "</tr>" for r in cells[1:])
    return f"<table><tr>{head}</tr>{body}</table>"


def _td(c: str) -> str:
    """A table cell; a verdict's cell carries the verdict as its class (its colour)."""
    m = re.fullmatch(r"<strong>(agrees|disagrees|inconclusive|not measured|"
                     r"not comparable)"
                     r"</strong>", c)
    return f"<td class='{m.group(1).replace(' ', '-')}'>{c}</td>" if m else f"<td>{c}</td>"


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")
