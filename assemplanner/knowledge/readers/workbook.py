"""Reader for Excel workbooks (.xlsx, .xlsm): routing sheets as plants keep them (issue 12 §2).

Every visible sheet that holds a step table is read (a header row with an Operation column and
another known column, tabular.py; a sheet may hold several tables, each under its own header);
other sheets (a cover, notes) are skipped. Merged cells count in every cell they cover (a product
cell merged down its rows, a title across the top); numbers are read as numbers (op 10, not
10.0; a time stored as a clock time in seconds); a formula counts with the value Excel saved
for it. The product comes from a product column, else the rows above the header (a title,
'Product: HC2', 'Product family: ...'), else the sheet's name ('HC2', 'Ball valve bv40', not
'Sheet1'), else, in a workbook with one step sheet, the file name. A row between the row that names
the product and the header ('Note: flush the test rig first.') is kept as a note of the product, a
warning naming its cell, as the Word and text readers keep a note line above the first step. Provenance is the sheet and
cell: a step's location is 'HC2!A5', an error names the cell ('HC2!F7: cannot read the time').
openpyxl is imported only here.
"""

from __future__ import annotations

import datetime as dt
import io

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.knowledge.readers.naming import name_from_label
from assemplanner.knowledge.readers.tabular import Context, Grid, Namer, grid_products, is_header, is_total_row

NAME = "xlsx"
MAX_CELLS = 2_000_000  # a sheet larger than this is no routing sheet (and would not fit in memory as text)


def cell_text(value: object) -> str:
    """A cell as text, numbers as numbers: 10 -> '10', 10.0 -> '10', 1.5 -> '1.5', 0:01:30 -> '90'."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value != value or value in (float("inf"), float("-inf")):
            return str(value)
        return str(int(value)) if value.is_integer() and abs(value) < 1e15 else f"{value:.10g}"
    if isinstance(value, dt.time):  # a duration typed as a clock time: its seconds
        return cell_text(value.hour * 3600 + value.minute * 60 + value.second + value.microsecond / 1e6)
    if isinstance(value, dt.timedelta):
        return cell_text(value.total_seconds())
    if isinstance(value, (dt.datetime, dt.date)):
        return value.isoformat()
    return str(value).strip()


def _quote(sheet: str) -> str:
    return sheet if sheet.replace("_", "").isalnum() else "'" + sheet.replace("'", "''") + "'"


def _open(data: bytes, source: str, data_only: bool):
    import zipfile

    import openpyxl

    try:
        return openpyxl.load_workbook(io.BytesIO(data), data_only=data_only, read_only=False)
    except zipfile.BadZipFile:
        raise InputError(
            "not an .xlsx workbook (not a zip package: an old .xls, a password-protected workbook or another file?); "
            "save it from Excel as .xlsx", source,
        ) from None
    except Exception as exc:  # openpyxl raises KeyError, ValueError, TypeError... on damaged packages
        raise InputError(f"cannot read the workbook ({type(exc).__name__}: {str(exc)[:200]})", source) from None


def sheets(data: bytes, source: str) -> list[tuple[str, list[list[str]], object]]:
    """(sheet name, rows of cell texts with merged cells filled, cell locator) of every visible sheet."""
    try:
        return _sheets(data, source)
    except InputError:
        raise
    except Exception as exc:  # a damaged sheet fails while it is read
        raise InputError(f"cannot read the workbook ({type(exc).__name__}: {str(exc)[:200]})", source) from None


def _sheets(data: bytes, source: str):
    from openpyxl.utils import get_column_letter

    book = _open(data, source, data_only=True)
    formulas = None
    out = []
    for ws in book.worksheets:
        if ws.sheet_state != "visible":
            continue
        if (ws.max_row or 0) * (ws.max_column or 0) > MAX_CELLS:
            raise InputError(f"sheet {ws.title!r} has {ws.max_row} rows x {ws.max_column} columns; too large for a routing sheet", source)
        grid = [[cell_text(v) for v in row] for row in ws.iter_rows(values_only=True)]
        for merged in ws.merged_cells.ranges:
            top = grid[merged.min_row - 1][merged.min_col - 1] if merged.min_row - 1 < len(grid) else ""
            for r in range(merged.min_row - 1, min(merged.max_row, len(grid))):
                for c in range(merged.min_col - 1, min(merged.max_col, len(grid[r]))):
                    grid[r][c] = top
        # A formula that was never calculated (a file written by a program, not Excel) has no value.
        if any(is_header(row) for row in grid):
            if formulas is None:
                formulas = _open(data, source, data_only=False)
            fws = formulas[ws.title]
            for r, row in enumerate(fws.iter_rows(values_only=True)):
                if r < len(grid) and is_total_row(grid[r]):
                    continue  # a Total row's sum is no step: an unsaved formula there does not matter
                for c, v in enumerate(row):
                    if isinstance(v, str) and v.startswith("=") and r < len(grid) and c < len(grid[r]) and not grid[r][c]:
                        raise InputError(
                            f"the cell holds a formula ({v[:60]}) with no saved value; open and save the workbook "
                            "in Excel, or type the value", f"{source}:{_quote(ws.title)}!{get_column_letter(c + 1)}{r + 1}",
                        )
        name = _quote(ws.title)
        out.append((ws.title, grid, lambda r, c, name=name: f"{name}!{get_column_letter(c + 1)}{r + 1}"))
    return out


def read(data: bytes, source: str) -> list[Product]:
    found = [(title, grid, locate) for title, grid, locate in sheets(data, source) if any(is_header(r) for r in grid)]
    if not found:
        raise InputError(
            "no sheet holds a step table (expected a header row with an Operation column and e.g. Time, Tools or Parts)",
            source,
        )
    products: list[Product] = []
    for title, grid, locate in found:
        namer = Namer(source, file_default=len(found) == 1, keep_notes=True)
        named = name_from_label(title)
        if named:
            namer.fallback = Context(id=named[1], kind=named[0], origin="file", location=f"{_quote(title)}!A1")
        products += grid_products([("grid", Grid(grid, locate))], source, namer)
    return products


def text(data: bytes, source: str) -> str:
    """The workbook as text (for the LLM extractor): each sheet's rows, cells separated by ' | '."""
    parts = []
    for title, grid, _ in sheets(data, source):
        parts.append(f"# {title}")
        parts += [" | ".join(row).rstrip(" |") for row in grid if any(row)]
    return "\n".join(parts)
