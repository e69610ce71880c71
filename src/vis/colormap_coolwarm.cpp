// Moreland's "cool to warm" diverging colour map: 33 sRGB-encoded entries at t = i/32.
//
// Kenneth Moreland, "Diverging Color Maps for Scientific Visualization", Advances in Visual
// Computing (ISVC 2009), LNCS 5876, pp. 92-103, and its expanded version; table
// CoolWarmFloat33.csv published with the paper (http://www.kennethmoreland.com/color-maps/),
// which the author offers for free use. Its byte form is the paper's table: (59,76,192) at 0,
// (221,221,221) at 0.5, (180,4,38) at 1. Transcribed digit for digit from matplotlib's
// lib/matplotlib/_cm.py, `_coolwarm_data` (matplotlib 3.6.3), which states it was generated
// from CoolWarmFloat33.csv; matplotlib lists the three channels separately, re-joined here.
#include "baryviz/vis/colormap.hpp"

namespace baryviz::vis::tables {
namespace {

constexpr Rgb k_coolwarm[33] = {
    {0.2298057f, 0.298717966f, 0.753683153f}, {0.26623388f, 0.353094838f, 0.801466763f},
    {0.30386891f, 0.406535296f, 0.84495867f}, {0.342804478f, 0.458757618f, 0.883725899f},
    {0.38301334f, 0.50941904f, 0.917387822f}, {0.424369608f, 0.558148092f, 0.945619588f},
    {0.46666708f, 0.604562568f, 0.968154911f}, {0.509635204f, 0.648280772f, 0.98478814f},
    {0.552953156f, 0.688929332f, 0.995375608f}, {0.596262162f, 0.726149107f, 0.999836203f},
    {0.639176211f, 0.759599947f, 0.998151185f}, {0.681291281f, 0.788964712f, 0.990363227f},
    {0.722193294f, 0.813952739f, 0.976574709f}, {0.761464949f, 0.834302879f, 0.956945269f},
    {0.798691636f, 0.849786142f, 0.931688648f}, {0.833466556f, 0.860207984f, 0.901068838f},
    {0.865395197f, 0.86541021f, 0.865395561f}, {0.897787179f, 0.848937047f, 0.820880546f},
    {0.924127593f, 0.827384882f, 0.774508472f}, {0.944468518f, 0.800927443f, 0.726736146f},
    {0.958852946f, 0.769767752f, 0.678007945f}, {0.96732803f, 0.734132809f, 0.628751763f},
    {0.969954137f, 0.694266682f, 0.579375448f}, {0.966811177f, 0.650421156f, 0.530263762f},
    {0.958003065f, 0.602842431f, 0.481775914f}, {0.943660866f, 0.551750968f, 0.434243684f},
    {0.923944917f, 0.49730856f, 0.387970225f}, {0.89904617f, 0.439559467f, 0.343229596f},
    {0.869186849f, 0.378313092f, 0.300267182f}, {0.834620542f, 0.312874446f, 0.259301199f},
    {0.795631745f, 0.24128379f, 0.220525627f}, {0.752534934f, 0.157246067f, 0.184115123f},
    {0.705673158f, 0.01555616f, 0.150232812f},
};

}  // namespace

std::span<const Rgb> coolwarm() { return k_coolwarm; }

}  // namespace baryviz::vis::tables
