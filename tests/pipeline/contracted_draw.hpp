#pragma once
namespace baryviz::test {
// draw() of one triangle, compiled with contraction on (contracted_draw.cpp).
void draw_in_contracted_translation_unit();
}  // namespace baryviz::test
