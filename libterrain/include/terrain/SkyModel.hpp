#pragma once

namespace terrain {

// What the procedural sky (no face images, no panorama) is made of (SkyboxDesc::model).
enum class SkyModel {
    // A zenith-to-horizon colour gradient with a sun disc: libterrain's first sky.
    Gradient,
    // Preetham, Shirley and Smits, "A Practical Analytic Model for Daylight" (SIGGRAPH 1999):
    // sky radiance from the sun's elevation and the air's turbidity, with a limb-darkened sun
    // disc and drifting procedural clouds drawn over it.
    Preetham,
};

} // namespace terrain
