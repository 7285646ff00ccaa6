#pragma once
// LDR-FLIP, the perceptual difference of Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström and
// Fairchild, "FLIP: A Difference Evaluator for Alternating Images", Proc. ACM Comput. Graph.
// Interact. Tech. 3(2), Article 15 (HPG 2020), written here from the paper's description: the
// error a viewer sees flipping between two sRGB images on a display at a given number of pixels
// per degree of visual angle, per pixel in [0, 1], and its mean.
//
// Colour pipeline (the paper's "color pipeline" section):
//  - sRGB-encoded values are linearised (IEC 61966-2-1), taken to CIE XYZ (sRGB primaries, D65)
//    and to the opponent space YyCxCz, the linear form of L*a*b*: Yy = 116 Y/Yn - 16,
//    Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn), with (Xn, Yn, Zn) the XYZ of RGB (1, 1, 1).
//  - Each channel is filtered by the spatial counterpart of its contrast sensitivity function,
//    modelled in frequency as a1 exp(-b1 f^2) + a2 exp(-b2 f^2) (f in cycles per degree) and in
//    space as a1 sqrt(pi/b1) exp(-pi^2 r^2/b1) + a2 sqrt(pi/b2) exp(-pi^2 r^2/b2) (r in degrees,
//    pixels / ppd), normalised to unit sum. The paper's parameters:
//      achromatic (Yy)   a1 = 1,    b1 = 0.0047, a2 = 0,    b2 = 1e-5
//      red-green (Cx)    a1 = 1,    b1 = 0.0053, a2 = 0,    b2 = 1e-5
//      blue-yellow (Cz)  a1 = 34.1, b1 = 0.04,   a2 = 13.5, b2 = 0.025
//    The kernels are square with radius ceil(3 sqrt(bmax / (2 pi^2)) ppd) pixels, bmax = 0.04,
//    three standard deviations of the widest Gaussian (10 pixels at 67 ppd).
//  - Back to linear RGB, clamped to [0, 1] (the filtered colour may leave the RGB cube), then to
//    CIE L*a*b* (same white) with the Hunt effect: a*, b* scaled by 0.01 L*.
//  - Colour difference HyAB (Abasi, Amani Tehran and Fairchild 2020): |dL*| + sqrt(da*^2 + db*^2).
//  - Non-linear remapping to [0, 1]: the difference is raised to qc = 0.7, as is the largest one in
//    the RGB cube, cmax = HyAB(Hunt(green), Hunt(blue))^qc; differences below pc cmax map linearly
//    to [0, pt), the rest linearly from pt to 1, with pc = 0.4 and pt = 0.95.
// Feature pipeline (the paper's "feature pipeline" section), on the unfiltered achromatic channel
// normalised to [0, 1] (Y/Yn):
//  - Edges: the gradient magnitude through the first derivative of a Gaussian, points: through
//    the second derivatives along x and along y (no cross term), each kernel normalised so its
//    positive taps sum to 1 and its negative taps to -1. The Gaussian's standard deviation is
//    sigma = 0.5 w ppd pixels with w = 0.082 degrees, its radius ceil(3 sigma) (9 pixels at 67 ppd).
//  - dEf = (max(| |edge_ref| - |edge_test| |, | |point_ref| - |point_test| |) / sqrt(2))^qf, qf = 0.5.
// Final error (the paper's combination of the two): dE = dEc^(1 - dEf); the pooled score is the
// mean of dE over all pixels.
//
// Checked against the published constants of the authors' implementation (NVlabs/flip): the
// same qc, pc, pt, w and qf and the same CSF terms; the cmax it hard-codes, 41.2761, agrees with
// the one computed here (41.2755) to 1.5e-5, the difference of a float and a double D65 white.
// Viewing condition: 67 pixels per degree, the paper's default (a 0.7 m wide 3840-pixel monitor
// seen from 0.7 m). Borders: every filter reads the nearest edge pixel beyond the image, so the
// map has the input's size and mirroring both images mirrors it.
#include "DisplayImage.h"

#include <vector>

namespace lucent::metrics {

struct FlipSettings
{
    double pixelsPerDegree = 67.0;
    bool keepErrorMap = false; ///< also return the per-pixel error (FlipResult::errorMap)
};

struct FlipResult
{
    double mean = 0.0;
    int width = 0;
    int height = 0;
    std::vector<float> errorMap; ///< per pixel in [0, 1], rows as the inputs'; empty unless asked for
};

/// Pixels per degree of a display `widthPixels` wide and `widthMetres` wide seen from
/// `distanceMetres`: distance * (pixels / width) * pi / 180.
double pixelsPerDegree(double distanceMetres, double widthMetres, int widthPixels);

/// FLIP of `test` against `reference` (same size; throws std::invalid_argument otherwise).
FlipResult flip(const DisplayImage& test, const DisplayImage& reference, const FlipSettings& settings = {});

} // namespace lucent::metrics
