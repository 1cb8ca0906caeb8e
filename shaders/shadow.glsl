// Shadow lookup shared by terrain and water: PCF over the light's depth map. Returns 0 (lit) to
// 1 (in shadow). With uShadowEnabled = 0 everything is lit.
uniform int uShadowEnabled;
uniform sampler2DShadow uShadowMap;
uniform mat4 uLightViewProjection;
uniform float uShadowBias;      // constant depth bias, depth units
uniform float uShadowSlopeBias; // extra bias times tan(angle to the light)
uniform int uShadowPcfRadius;   // kernel radius in texels (0 = hard)
uniform float uShadowStrength;  // 1: no diffuse light in shadow

float shadowAmount(vec3 world, vec3 normal, vec3 toLight) {
    if (uShadowEnabled == 0) {
        return 0.0;
    }
    vec4 light = uLightViewProjection * vec4(world, 1.0);
    vec3 p = light.xyz / light.w * 0.5 + 0.5;
    if (p.z > 1.0 || p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0) {
        return 0.0;
    }
    float cosTheta = clamp(dot(normalize(normal), normalize(toLight)), 0.05, 1.0);
    float tanTheta = sqrt(1.0 - cosTheta * cosTheta) / cosTheta;
    float bias = uShadowBias + uShadowSlopeBias * min(tanTheta, 10.0);
    vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
    float lit = 0.0;
    float taps = 0.0;
    for (int y = -uShadowPcfRadius; y <= uShadowPcfRadius; ++y) {
        for (int x = -uShadowPcfRadius; x <= uShadowPcfRadius; ++x) {
            lit += texture(uShadowMap, vec3(p.xy + vec2(x, y) * texel, p.z - bias));
            taps += 1.0;
        }
    }
    return (1.0 - lit / taps) * uShadowStrength;
}
