#!/usr/bin/env python3
"""CTest driver for tools/report/make_report.py: renders the report of a synthetic run folder
and of a synthetic sweep folder, loads the run's page in headless Chromium and checks that
it loads, that every embedded image decoded (the page's own script writes data-images-ok),
that the summary values, captions and warnings are there and that nothing is fetched from
outside the page.  A negative control with a corrupt PNG must be reported as not decoded.

    python3 tests/report/test_report.py WORK_DIR CHROMIUM
"""
import pathlib
import re
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "tests" / "plots"))
import synthetic  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print(f"FAIL: {message}")


def small_png(path: pathlib.Path, title: str):
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1, 2], [0, 1, 4], label=title)
    ax.set_title(title)
    ax.legend()
    fig.savefig(path, dpi=60)
    plt.close(fig)


def render(folder: pathlib.Path) -> str:
    result = subprocess.run([sys.executable, str(ROOT / "tools" / "report" / "make_report.py"),
                             str(folder)], capture_output=True, text=True, timeout=60)
    check(result.returncode == 0, f"make_report.py {folder}: exit {result.returncode}\n{result.stderr}")
    return (folder / "report.html").read_text(encoding="utf-8")


def dump_dom(chromium: str, page: pathlib.Path, profile: pathlib.Path) -> str:
    """The page's DOM after its scripts ran, as headless Chromium sees it."""
    result = subprocess.run(
        [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
         f"--user-data-dir={profile}", "--virtual-time-budget=5000", "--dump-dom",
         page.resolve().as_uri()], capture_output=True, text=True, timeout=60)
    check(result.returncode == 0, f"chromium exit {result.returncode}: {result.stderr[-2000:]}")
    return result.stdout


def test_run_report(work: pathlib.Path, chromium: str):
    folder = work / "run"
    synthetic.write_run(folder)
    small_png(folder / "fld_strains.png", "FLD")
    small_png(folder / "history.png", "history")
    small_png(folder / "force_chains_stage3.png", "chains")
    small_png(folder / "my_extra_plot.png", "extra")
    text = render(folder)
    check(len(re.findall(r'<img [^>]*src="data:image/png;base64,', text)) == 4,
          "expected 4 images embedded as data URIs")
    external = re.findall(r'(?:src|href)="(?!data:|#)([^"]*)"', text)
    check(external == [], f"external resources referenced: {external}")
    check("<link" not in text and "@import" not in text, "a style sheet is loaded from outside")

    dom = dump_dom(chromium, folder / "report.html", work / "profile")
    check('data-images-ok="true"' in dom, "not every image decoded in Chromium")
    check('data-images-decoded="4/4"' in dom, "image count wrong in the decoded DOM")
    for value in ("39.6", "0.652", "47.5", "28800", "cone", "concurrent"):
        check(re.search(rf">\s*{re.escape(value)}\s*<", dom) is not None,
              f"summary value {value} not shown")
    check("Forming limit diagram: the FLC" in dom, "the caption of fld_strains.png is missing")
    check("Force chains of the bed at stage 3" in dom, "the force-chain caption is missing")
    check(re.search(r"<figcaption>my_extra_plot\.png", dom) is not None,
          "an unknown PNG is not captioned by its name")
    check("warning: bed porosity spreads 4.2 % over its height" in dom, "first warning missing")
    check("Warning: stage 3 needed 12 settle passes" in dom, "second warning missing")
    check("stage 2: H = 16 mm" not in dom, "a line without 'warning' was listed as a warning")
    check("0:20:35" in dom, "wall time not shown as h:mm:ss")
    check("blank_diameter = &quot;0.125 m&quot;" in dom or 'blank_diameter = "0.125 m"' in dom,
          "case.toml not shown")

    # Negative control: a PNG that does not decode must be reported as such.
    (folder / "broken.png").write_bytes(b"\x89PNG\r\n\x1a\nthis is not an image")
    render(folder)
    dom = dump_dom(chromium, folder / "report.html", work / "profile")
    check('data-images-ok="false"' in dom and 'data-images-decoded="4/5"' in dom,
          "a corrupt image was not detected: the image check cannot fail")


def test_sweep_report(work: pathlib.Path):
    folder = work / "sweep"
    synthetic.write_sweep(folder, 2)
    small_png(folder / "sweep_window.png", "window")
    small_png(folder / "sweep_vs_tools_holder_gap_ratio.png", "gap")
    text = render(folder)
    check("hgmf sweep:" in text, "not recognised as a sweep folder")
    check("9 cases, 1 failed." in text, "case count wrong")
    check(text.count('<tr class="failed">') == 1, "the failed case is not marked")
    check("process.temperature" in text and "tools.holder_gap_ratio" in text, "varied keys missing")
    check("Summary scalars of every case against tools.holder_gap_ratio." in text,
          "sweep_vs caption does not name the key")
    check("Process window: safe and fracturing cases" in text, "window caption missing")


def main():
    work, chromium = pathlib.Path(sys.argv[1]), sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    if shutil.which(chromium) is None:
        print(f"FAIL: no Chromium '{chromium}'; install the Debian package chromium")
        return 1
    test_run_report(work, chromium)
    test_sweep_report(work)
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("report: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
