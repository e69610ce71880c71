#pragma once
// Numbers in messages and reports, written with std::to_chars: independent of the C locale (a
// host application's setlocale cannot turn "0.5" into "0,5") and the same on every platform.
#include <string>

namespace baryviz {

// Six significant digits, the shorter of fixed and exponent notation, as printf's %g:
// "2", "0.5", "1e-05", "65535", "inf", "-inf", "nan".
std::string number_text(double value);

// The shortest text that reads back as the same float: values a few ULP apart print differently.
std::string float_text(float value);

}  // namespace baryviz
