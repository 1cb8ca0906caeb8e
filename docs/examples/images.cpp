// Images: pixel types, typed views, saving and loading with limits.

#include "ExampleCheck.hpp"

#include <terrain/Error.hpp>
#include <terrain/Image.hpp>
#include <terrain/ImageLoadOptions.hpp>
#include <terrain/PixelType.hpp>

#include <cstdio>
#include <filesystem>

int main() {
    const std::filesystem::path dir = "images-output";
    std::filesystem::create_directories(dir);

    // [image]
    terrain::Image image(4, 2, 1, terrain::PixelType::U16); // zero-filled, one channel
    image.u16()[1] = 65535;                                 // row 0 (top), column 1
    const float white = image.normalized(1, 0, 0);          // 1.0: U16 maps 0..65535 to 0..1
    const terrain::Image linear = image.converted(terrain::PixelType::F32);
    image.save(dir / "ramp.png"); // 16-bit PNG, written to a temporary name and renamed
    const terrain::Image back = terrain::Image::load(dir / "ramp.png");
    // [image]
    example::check(white == 1.0f, "normalized() maps 65535 to 1");
    example::check(linear.f32()[1] == 1.0f && linear.f32()[0] == 0.0f,
                   "converted(F32) normalises the integer range");
    example::check(back.pixelType() == terrain::PixelType::U16 && back.width() == 4 &&
                       back.height() == 2 && back.u16()[1] == 65535,
                   "a 16-bit PNG reads back as U16 with the same samples");
    example::check(terrain::bytesPerChannel(back.pixelType()) == 2, "U16 has 2 bytes a channel");

    // [image-load-options]
    bool refused = false;
    try {
        // The limit is checked against the header before any pixel is decoded.
        terrain::Image::load(dir / "ramp.png", {.maxBytes = 8});
    } catch (const terrain::Error& error) {
        std::printf("%s\n", error.what()); // names the file and the limit
        refused = true;
    }
    // [image-load-options]
    example::check(refused, "a 16-byte image is refused under an 8-byte limit");
    std::printf("%s image %dx%d read back\n", terrain::toString(back.pixelType()), back.width(),
                back.height());
    return 0;
}
