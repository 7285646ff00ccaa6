#!/usr/bin/python3
"""Image error against a reference EXR, and averaging EXRs into a reference (run with
/usr/bin/python3: it needs python3-numpy and python3-openimageio).

  compare.py diff IMAGE REFERENCE [--mask-black] [--mask-emitters V]   -> one JSON line
  compare.py average OUT.exr IN.exr...             -> OUT = mean of the inputs (RGB)

diff reports, over RGB:
  rmse      sqrt(mean((x - r)^2))
  relmse    mean((x - r)^2 / (r^2 + 0.01)), per channel then averaged (the denoising literature's
            relative MSE; the 0.01 keeps dark pixels from dominating)
  mean_ratio  mean(x) / mean(r) per channel: 1 when both images hold the same energy; a
            systematic difference between renderers shows here, not in noise
  mean_abs_rel  mean(|x - r|) / mean(r), the mean relative difference of the images
  relmse_trimmed  relmse with the 0.1% of pixels of highest relative error left out: one rare
            path of a delta light's caustic (a glint) found by the reference and missed by the
            image, or the other way round, can hold a quarter of relmse on its own
--mask-black leaves out pixels where the reference is exactly black (rays that hit nothing
under a black world), so they neither dilute nor inflate the averages. --mask-emitters V leaves out
pixels within 2 pixels of a reference pixel brighter than V (a light seen directly): its edge
pixels differ with the pixel filter's implementation and would swamp the mean ratio."""
import json
import sys

import numpy as np
import OpenImageIO as oiio


def read_rgb(path):
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise SystemExit(f"compare.py: cannot open {path}: {oiio.geterror()}")
    spec = inp.spec()
    names = list(spec.channelnames)
    pixels = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    inp.close()
    try:
        idx = [names.index(c) for c in ("R", "G", "B")]
    except ValueError:
        raise SystemExit(f"compare.py: {path} has no R, G, B channels ({names})")
    return np.asarray(pixels, dtype=np.float64).reshape(spec.height, spec.width, spec.nchannels)[:, :, idx]


def write_rgb(path, rgb):
    h, w, _ = rgb.shape
    spec = oiio.ImageSpec(w, h, 3, oiio.FLOAT)
    spec.attribute("compression", "zip")
    out = oiio.ImageOutput.create(path)
    if out is None or not out.open(path, spec):
        raise SystemExit(f"compare.py: cannot write {path}: {oiio.geterror()}")
    out.write_image(rgb.astype(np.float32))
    out.close()


def dilate(mask, r):
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(mask, dy, 0), dx, 1)
    return out


TRIMMED_SHARE = 0.001


def diff(image, reference, mask_black, emitters_above=None):
    x, r = read_rgb(image), read_rgb(reference)
    if x.shape != r.shape:
        raise SystemExit(f"compare.py: {image} is {x.shape[1]}x{x.shape[0]}, {reference} is {r.shape[1]}x{r.shape[0]}")
    bad = int(np.count_nonzero(~np.isfinite(x)) + np.count_nonzero(x < 0))
    x = np.where(np.isfinite(x), x, 0.0)
    keep = np.ones(x.shape[:2], bool)
    if mask_black:
        keep = r.max(axis=2) > 0.0
    if emitters_above is not None:
        keep &= ~dilate(r.max(axis=2) > emitters_above, 2)
    xs, rs = x[keep], r[keep]
    err = xs - rs
    mean_r = rs.mean(axis=0)
    per_pixel = np.mean(err ** 2 / (rs ** 2 + 0.01), axis=1)
    worst = int(len(per_pixel) * TRIMMED_SHARE)
    trimmed = np.sort(per_pixel)[:len(per_pixel) - worst] if worst else per_pixel
    return {
        "image": image,
        "reference": reference,
        "pixels": int(keep.sum()),
        "rmse": float(np.sqrt(np.mean(err ** 2))),
        "relmse": float(np.mean(err ** 2 / (rs ** 2 + 0.01))),
        # Averaged over all kept pixels, so that it compares with relmse (the left-out ones count 0).
        "relmse_trimmed": float(trimmed.sum() / max(len(per_pixel), 1)),
        "mean_ratio": [float(v) for v in xs.mean(axis=0) / np.maximum(mean_r, 1e-12)],
        "mean_abs_rel": float(np.abs(err).mean() / max(rs.mean(), 1e-12)),
        "nonfinite_or_negative": bad,
    }


def main(argv):
    if len(argv) >= 3 and argv[0] == "diff":
        rest = argv[3:]
        above = float(rest[rest.index("--mask-emitters") + 1]) if "--mask-emitters" in rest else None
        print(json.dumps(diff(argv[1], argv[2], "--mask-black" in rest, above)))
    elif len(argv) >= 3 and argv[0] == "average":
        images = [read_rgb(p) for p in argv[2:]]
        write_rgb(argv[1], np.mean(images, axis=0))
        print(argv[1])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
