// Form factors in closed form, the oracles the sampled and rendered methods are measured against
// (Howell, "A Catalog of Radiation Heat Transfer Configuration Factors", 3rd ed. 2010; Siegel and
// Howell, "Thermal Radiation Heat Transfer", appendix C). F_12 is the fraction of the energy
// leaving surface 1 that arrives at surface 2 (area-to-area), or leaving a differential area dA_1
// (point-to-area).
#pragma once

namespace cgw {

// Two equal a x b rectangles, parallel, directly opposite at distance c (Howell C-11):
// X = a/c, Y = b/c,
// F = 2/(pi X Y) [ ln sqrt((1+X^2)(1+Y^2)/(1+X^2+Y^2)) + X sqrt(1+Y^2) atan(X/sqrt(1+Y^2))
//                  + Y sqrt(1+X^2) atan(Y/sqrt(1+X^2)) - X atan X - Y atan Y ].
// Unit squares at distance 1: 0.199825.
double parallel_rectangles_form_factor(double a, double b, double c);

// Two rectangles at 90 degrees sharing an edge of length l; rectangle 1 is w wide away from the
// edge, rectangle 2 is h wide (Howell C-14): W = w/l, H = h/l,
// F_12 = 1/(pi W) [ W atan(1/W) + H atan(1/H) - sqrt(H^2+W^2) atan(1/sqrt(H^2+W^2))
//        + 1/4 ln( (1+W^2)(1+H^2)/(1+W^2+H^2) * (W^2(1+W^2+H^2)/((1+W^2)(W^2+H^2)))^(W^2)
//                                             * (H^2(1+W^2+H^2)/((1+H^2)(W^2+H^2)))^(H^2) ) ].
// Unit squares: 0.200044.
double perpendicular_rectangles_form_factor(double l, double w, double h);

// A differential area facing a parallel coaxial disk of radius r at distance h:
// F = r^2 / (h^2 + r^2).
double point_to_disk_form_factor(double r, double h);

// A differential area facing a parallel a x b rectangle at distance c, the area on the normal
// through one corner of the rectangle: A = a/c, B = b/c,
// F = 1/(2 pi) [ A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2)) ].
double point_to_corner_rectangle_form_factor(double a, double b, double c);

}  // namespace cgw
