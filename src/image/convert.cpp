#include "baryviz/image/convert.hpp"

#include <cstring>
#include <type_traits>

namespace baryviz {

namespace {

template <class Out, class In, class F>
RgbaImage<Out> map_channels(const RgbaImage<In>& in, F convert) {
    RgbaImage<Out> out = RgbaImage<Out>::uninitialized(in.width, in.height);
    const std::size_t n = in.pixels.size();
    for (std::size_t i = 0; i < n; ++i) out.pixels[i] = convert(in.pixels[i]);
    return out;
}

}  // namespace

ImageRGBA8 to_rgba8(const AnyImage& image) {
    return std::visit(
        [](const auto& in) -> ImageRGBA8 {
            using Channel = typename std::decay_t<decltype(in)>::channel_type;
            if constexpr (std::is_same_v<Channel, std::uint8_t>) {
                return in;
            } else if constexpr (std::is_same_v<Channel, std::uint16_t>) {
                return map_channels<std::uint8_t>(in, unorm8_from_unorm16);
            } else {
                return map_channels<std::uint8_t>(in, unorm8_from_float_channel);
            }
        },
        image);
}

ImageRGBA16 to_rgba16(const ImageRGBA32F& image) { return map_channels<std::uint16_t>(image, unorm16_from_float_channel); }

ImageRGBA32F to_rgba32f(const ImageRGBA8& image) {
    return map_channels<float>(image, [](std::uint8_t v) { return static_cast<float>(v) / 255.0f; });
}

}  // namespace baryviz
