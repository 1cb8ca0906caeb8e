// Shadow lookup shared by terrain and water: PCF over the light's depth map. Returns 0 (lit) to
// uShadowStrength (in shadow). With uShadowEnabled false everything is lit. The light-space
// position comes from the vertex shader (shadow_vertex.glsl): one matrix product per vertex, not
// per fragment.
uniform bool uShadowEnabled;
uniform sampler2DShadow uShadowMap;
uniform float uShadowBias;      // constant depth bias, depth units
uniform float uShadowSlopeBias; // extra bias times tan(angle to the light)
// Kernel radius in texels; each tap is a 2x2 hardware PCF. uShadowPcf is radius > 0: a variant
// constant, because llvmpipe runs the kernel's loop once even for radius 0 (a second tap, masked
// off), which cost the single-tap default 3% of a frame.
uniform bool uShadowPcf;
uniform int uShadowPcfRadius;
uniform float uShadowStrength;  // 1: no diffuse light in shadow
uniform vec2 uShadowTexel;      // 1 / shadow map size

float shadowAmount(vec4 lightClip, vec3 normal, vec3 toLight) {
    if (!uShadowEnabled) {
        return 0.0;
    }
    vec3 p = lightClip.xyz / lightClip.w * 0.5 + 0.5;
    if (p.z > 1.0 || p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0) {
        return 0.0;
    }
    float cosTheta = clamp(dot(normal, toLight), 0.1, 1.0);
    float bias = uShadowBias + uShadowSlopeBias * sqrt(1.0 - cosTheta * cosTheta) / cosTheta;
    float depth = p.z - bias;
    if (!uShadowPcf) {
        return (1.0 - texture(uShadowMap, vec3(p.xy, depth))) * uShadowStrength;
    }
    float lit = 0.0;
    float taps = 0.0;
    for (int y = -uShadowPcfRadius; y <= uShadowPcfRadius; ++y) {
        for (int x = -uShadowPcfRadius; x <= uShadowPcfRadius; ++x) {
            lit += texture(uShadowMap, vec3(p.xy + vec2(x, y) * uShadowTexel, depth));
            taps += 1.0;
        }
    }
    return (1.0 - lit / taps) * uShadowStrength;
}
