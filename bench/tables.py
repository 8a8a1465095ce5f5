"""What the benchmark harnesses write: their rows as a CSV (every key) and as the Markdown
table the docs show (chosen columns, formatted)."""
import csv


def write_rows(csv_path: str, md_path: str, rows: list, columns: list, title: str = "") -> None:
    """``rows`` (dicts) into ``csv_path``; into ``md_path`` a table of ``columns``, each
    (header, function of a row giving the cell's text), after an optional ``title`` line."""
    with open(csv_path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(md_path, "w") as fh:
        if title:
            fh.write(title + "\n\n")
        fh.write("| " + " | ".join(h for h, _ in columns) + " |\n")
        fh.write("|" + "---|" * len(columns) + "\n")
        for r in rows:
            fh.write("| " + " | ".join(cell(r) for _, cell in columns) + " |\n")
