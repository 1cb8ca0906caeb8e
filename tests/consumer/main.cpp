// Built by the install-consume test against the installed libterrain only.
#include <terrain/terrain.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    try {
        auto context = terrain::createHeadlessContext({.width = 64, .height = 48});
        const terrain::Image frame = context->readPixels();
        if (argc > 1) {
            frame.save(argv[1]);
        }
        std::printf("consumer: %s on %s, %dx%d frame\n", terrain::toString(context->backend()),
                    context->rendererName().c_str(), frame.width(), frame.height());
        return frame.width() == 64 && frame.height() == 48 ? 0 : 1;
    } catch (const terrain::Error& error) {
        std::fprintf(stderr, "consumer: %s\n", error.what());
        return 2;
    }
}
