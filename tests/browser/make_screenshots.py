"""Screenshots of the web report for the README: the b3 card and the findings list.

    .venv/bin/eqaudit audit -q && .venv/bin/python tests/browser/make_screenshots.py

writes docs/screenshots/b3-card.png and docs/screenshots/findings.png from report/index.html
(or the page given as the argument) with headless Chromium (``$EQAUDIT_CHROMIUM`` or
``/usr/bin/chromium``).
"""
from __future__ import annotations

import sys
from pathlib import Path

from eqaudit_chromium import Browser, shoot

ROOT = Path(__file__).resolve().parents[2]


def main(argv: list[str]) -> int:
    page = Path(argv[0]) if argv else ROOT / "report" / "index.html"
    if not page.is_file():
        print(f"make_screenshots: no {page}; run `eqaudit audit` first", file=sys.stderr)
        return 2
    with Browser() as b:
        b.open(page.resolve().as_uri())
        for png in shoot(b, ROOT / "docs" / "screenshots"):
            print(png.relative_to(ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
