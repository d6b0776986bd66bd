"""Every page of the built documentation site, opened in headless Chromium and saved as a screenshot.

    python scripts/site_screenshots.py SITE_DIR OUT_DIR [--browser chromium] [--width 1280] [--height 2400]

``SITE_DIR`` is what ``mkdocs build --site-dir SITE_DIR`` wrote.  Each page's screenshot is
``OUT_DIR/<page path with / as __>.png``; a page that the browser cannot render, or that renders blank
(one colour, or nothing below the header bar), is an error naming the page.  CI runs it when it can
install Chromium (Debian's package); the screenshots are for people to look at.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from pathlib import Path


def pages(site: Path) -> list[Path]:
    return sorted(p for p in site.rglob("index.html") if "assets" not in p.parts and "search" not in p.parts)


def shot(browser: str, page: Path, out: Path, width: int, height: int) -> str | None:
    """Screenshot ``page`` into ``out``; the reason it is unusable, or None."""
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run"]
    cmd += [f"--window-size={width},{height}", f"--screenshot={out}", page.as_uri()]
    try:
        subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)
    except subprocess.TimeoutExpired:
        return "the browser did not finish in 120 s"
    if not out.is_file() or out.stat().st_size < 2000:
        return "no screenshot written"
    from matplotlib.image import imread

    img = imread(out)[..., :3]
    body = img[int(0.1 * img.shape[0]) :]  # below the header bar
    if float(body.std()) < 0.02:
        return "the page renders blank below its header"
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python scripts/site_screenshots.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("site")
    ap.add_argument("out")
    ap.add_argument("--browser", default="chromium")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=2400)
    args = ap.parse_args(argv)
    site, out = Path(args.site), Path(args.out)
    if shutil.which(args.browser) is None:
        sys.stderr.write(f"error: --browser: {args.browser} not found; expected a Chromium on PATH\n")
        return 2
    found = pages(site)
    if not found:
        sys.stderr.write(f"error: {site}: no pages; expected the folder mkdocs build wrote\n")
        return 2
    out.mkdir(parents=True, exist_ok=True)
    bad = []
    for page in found:
        name = "__".join(page.relative_to(site).parent.parts) or "home"
        why = shot(args.browser, page, out / f"{name}.png", args.width, args.height)
        if why:
            bad.append(f"{page.relative_to(site)}: {why}")
    for line in bad:
        sys.stderr.write(f"error: {line}\n")
    print(f"site screenshots: {len(found) - len(bad)} of {len(found)} pages in {out}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
