"""Soft shadows against Cycles inside the shadowed region (devkit/soft_shadow_scene.py), for
Lucent's filters and EEVEE, and the surface pass's time per filter:

    .venv/bin/python scripts/soft_shadow_report.py              # 1024 spp reference
    .venv/bin/python scripts/soft_shadow_report.py --samples 256
    .venv/bin/python scripts/soft_shadow_report.py --bins     # where PCSS's error is

--bins adds, per case, the default filter's error binned by Cycles' visibility there (its
shadowed render over its unshadowed one): a penumbra too narrow is too dark in the low bins
and too bright in the high ones.

Prints the Markdown table of docs/SHADOWS.md "Soft shadows".
"""

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT)]

import bpy  # noqa: E402

from devkit.load import load_lucent  # noqa: E402
from devkit.timing import warm_render_seconds  # noqa: E402

load_lucent()

from devkit import soft_shadow_scene as soft  # noqa: E402
from devkit.builders import EEVEE  # noqa: E402
from devkit.comparison_scene import render_cycles  # noqa: E402

VISIBILITY_BINS = (0.0, 0.05, 0.2, 0.4, 0.6, 0.8, 0.98)


def visibility_bins(folder, case, reference, region, ours) -> list:
    """Lines of the default filter's error per bin of Cycles' visibility: the pixels, the
    mean signed error over the bin's mean, the bin's share of the region's absolute error."""
    free = render_cycles(folder, 64, light=soft.CASES[case], shadows=False, size=soft.SIZE)
    y_ref, y_ours = soft.luminance(reference), soft.luminance(ours)
    visibility = y_ref / soft.luminance(free["Combined"]).clip(min=1e-6)
    total = abs(y_ours - y_ref)[region].sum()
    lines = []
    for low, high in zip(VISIBILITY_BINS[:-1], VISIBILITY_BINS[1:], strict=True):
        bin_ = region & (visibility >= low) & (visibility < high)
        if bin_.any():
            signed = (y_ours - y_ref)[bin_].mean() / y_ref[bin_].mean()
            share = abs(y_ours - y_ref)[bin_].sum() / total
            lines.append(
                f"  visibility {low:.2f}-{high:.2f}: {int(bin_.sum())} px, "
                f"{100 * signed:+.1f} % signed, {100 * share:.0f} % of the error"
            )
    return lines


FILTERS = ("PCF", "POISSON", "PCSS")


def frame_seconds(case, shadow_filter, size=(960, 540), repeats=3) -> float:
    """Best warm final render of the case at `size`, 8 AA samples."""
    folder = Path(tempfile.mkdtemp())
    soft.render_engine(folder, case, size=(64, 48), shadow_filter=shadow_filter)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = size
    return warm_render_seconds(repeats)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=1024)
    parser.add_argument("--bins", action="store_true", help="the PCSS error by visibility")
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp())
    header = "| case | " + " | ".join(f"Lucent {f}" for f in FILTERS) + " | EEVEE |"
    rows, times, bins = [], [], []
    for case in soft.CASES:
        reference, region = soft.cycles_reference(folder, case, args.samples)
        errors = [
            soft.region_error(soft.render_engine(folder, case, shadow_filter=f), reference, region)
            for f in FILTERS
        ]
        if args.bins:
            default = soft.render_engine(folder, case)
            bins += [case, *visibility_bins(folder, case, reference, region, default)]
        eevee = soft.region_error(soft.render_engine(folder, case, EEVEE), reference, region)
        cells = " | ".join(f"{100 * e:.1f} %" for e in [*errors, eevee])
        rows.append(f"| {case} ({int(region.sum())} px) | {cells} |")
        times.append(
            f"| {case} | " + " | ".join(f"{frame_seconds(case, f):.3f} s" for f in FILTERS) + " |"
        )
    print(f"Cycles {args.samples} spp, max bounces 0; mean |dY| / mean Y in the shadowed region\n")
    print(header)
    print("|---|" + "---:|" * (len(FILTERS) + 1))
    print("\n".join(rows))
    print("\nWarm final render, 960 x 540, 8 AA samples\n")
    print("| case | " + " | ".join(FILTERS) + " |")
    print("|---|" + "---:|" * len(FILTERS))
    print("\n".join(times))
    if bins:
        print("\nPCSS (the default) by Cycles' visibility\n")
        print("\n".join(bins))


if __name__ == "__main__":
    main()
