// The README's first program, verbatim (README.md quotes this region; example-snippets checks it):
// one headless frame of the default scene saved as frame.png.

// [quickstart]
#include <terrain/terrain.hpp>

int main() {
    auto context =
        terrain::createHeadlessContext({.width = 800, .height = 600}); // EGL, else OSMesa
    terrain::SceneDesc desc; // the reference engine's defaults
    terrain::Scene scene(*context, desc);
    terrain::Camera camera(desc.camera);
    scene.update(camera, 1.0f / 60.0f);
    scene.render(camera);
    context->readPixels().save("frame.png");
}
// [quickstart]
