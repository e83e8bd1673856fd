"""The reproduction report as markdown and html."""

from __future__ import annotations


def _provenance_line(p: dict | None) -> list[str]:
    if not p:
        return []
    dirty = " with uncommitted changes" if p.get("dirty") else ""
    files = ", ".join(p.get("config_file") or []) or "config"
    return [f"Provenance: springflow {p.get('springflow_version')}, commit "
            f"{(p.get('commit') or 'unknown')[:12]}{dirty}; {files} (hash "
            f"{p.get('config_hash')}); LAMMPS {p.get('lammps_version')}; {p.get('date')}.", ""]


def to_markdown(rep: dict) -> str:
    lines = ["# Reproduction report", "",
             "Each quantitative claim of *Geometry and dynamics of spring networks of spherical "
             "topology* beside what this workflow measures. Verdicts are computed from the "
             "product JSONs with the stated tolerance (springflow/report/).", "",
             f"Agrees: {rep['counts']['agrees']}, disagrees: {rep['counts']['disagrees']}, "
             f"not measured: {rep['counts']['not measured']}.", "",
             *_provenance_line(rep.get("provenance")),
             "| id | section | claim | paper | measured | uncertainty | unit | verdict "
             "| reason | command |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]

    def fmt(x):
        return "–" if x is None else f"{x:.4g}"

    def cell(text):
        return str(text).replace("|", "\\|")

    for c in rep["claims"]:
        why = c["reason"] or c["how"]
        note = f"; {c['note']}" if c["note"] else ""
        lines.append(f"| {c['id']} | {c['section']} | {cell(c['claim'])} | "
                     f"{fmt(c['paper_value'])} | {fmt(c['measured_value'])} | "
                     f"{fmt(c['uncertainty'])} | {c.get('unit', '')} | **{c['verdict']}** | "
                     f"{cell(why + note)} | `{c['command']}` |")
    return "\n".join(lines) + "\n"


def to_html(md_table: str) -> str:
    import html
    import re

    def inline(text: str) -> str:
        """The markdown the report uses, as html: **strong**, *emphasis*, `code`."""
        t = html.escape(text)
        t = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", t)
        t = re.sub(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])", r"<em>\1</em>", t)
        return re.sub(r"`(.+?)`", r"<code>\1</code>", t)

    rows = [ln for ln in md_table.splitlines() if ln.startswith("|") and "---" not in ln]
    cells = [[inline(c.strip().replace("\\|", "|"))
              for c in re.split(r"(?<!\\)\|", r.strip()[1:-1])] for r in rows]
    head = "".join(f"<th>{c}</th>" for c in cells[0])
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in cells[1:])
    lines = md_table.splitlines()
    first_row = next(i for i, ln in enumerate(lines) if ln.startswith("|"))
    intro = "".join(f"<p>{inline(ln)}</p>" for ln in lines[1:first_row]
                    if ln and not ln.startswith("#"))
    return ("<!doctype html><html><head><meta charset='utf-8'><title>Reproduction report"
            "</title><style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
            "table{border-collapse:collapse}td,th{border:1px solid #999;padding:3px 6px;"
            "font-size:13px;vertical-align:top}</style></head><body><h1>Reproduction report"
            f"</h1>{intro}<table><tr>{head}</tr>{body}</table></body></html>\n")
