// vis::ValueRange (include/baryviz/vis/value_range.hpp): the display range [lo, hi] of a colour map.
struct ValueRange {
    float lo;
    float hi;
};
