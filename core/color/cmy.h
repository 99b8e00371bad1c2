// CMY, the subtractive model of hard-copy devices (青 cyan, 品红 magenta, 黄 yellow): each ink
// takes away its complement from white. Foley, van Dam, Feiner, Hughes, Computer Graphics:
// Principles and Practice (2nd ed., 1990) §13.3.2: (C, M, Y) = (1, 1, 1) - (R, G, B).
#pragma once

#include <glm/glm.hpp>

namespace cgw {

glm::dvec3 rgb_to_cmy(const glm::dvec3& rgb);
glm::dvec3 cmy_to_rgb(const glm::dvec3& cmy);

}  // namespace cgw
