#version 330 core
// The HDR frame to the output in one pass: exposure, tone mapping (ACES filmic in Narkowicz's fit,
// or a clamp), and FXAA in its "console" form (Timothy Lottes, NVIDIA, 2009-2011) on the
// tone-mapped values: where the local contrast of luma is high, blend along the edge found from
// the four diagonal neighbours. One pass, no intermediate target: each tap is tone mapped as it
// is read (a few multiply-adds, the neighbours' luminance alone; a second full-screen pass costs
// more on a software rasteriser than the tone mapping it saves). Writes linear colour; the output
// encodes it as sRGB (GL_FRAMEBUFFER_SRGB).
uniform sampler2D uHdr; // bilinear: FXAA samples between pixels along an edge
uniform float uExposure;
uniform bool uAces;
uniform bool uFxaa;
uniform vec2 uTexel; // 1 / frame size
// A low-resolution particle layer (premultiplied colour, coverage in alpha) over the frame, here
// rather than in a blend pass of its own. FXAA finds edges in the frame with the layer as it is at
// the pixel over all its taps (so fog dims an edge's contrast as it does in the output), and its
// taps along an edge take it the same way: the layer is smooth (bilinear, a few
// frame pixels a texel) over FXAA's span, and one fetch a pixel is what llvmpipe can afford (it
// runs every tap for every pixel, edge or not: five fetches of the layer cost it a third of the
// pass).
uniform bool uLayered;
uniform sampler2D uLayer;
uniform vec4 uLayerTint; // the layer's texels times this are its premultiplied colour
vec4 pixelLayer = vec4(0.0); // the layer at this pixel, set once by main()

out vec4 fragColour;

// Krzysztof Narkowicz, "ACES Filmic Tone Mapping Curve" (2015): a rational fit of the ACES
// reference rendering and output transforms. A macro, for a float or a vec3 alike.
#define ACES_FILMIC(x) clamp(((x) * (2.51 * (x) + 0.03)) / ((x) * (2.43 * (x) + 0.59) + 0.14), 0.0, 1.0)

vec3 toneMap(vec3 hdr) {
    vec3 x = max(hdr * uExposure, vec3(0.0));
    return uAces ? ACES_FILMIC(x) : min(x, vec3(1.0));
}

// FXAA's perceptual luma of a linear HDR colour: the tone curve applied to its luminance (one
// curve instead of three per tap: within a few percent of the luminance of the tone-mapped colour
// but for saturated colours, and FXAA only compares lumas), the square root standing in for the
// sRGB curve.
const vec3 kLumaWeights = vec3(0.299, 0.587, 0.114);
float toneMapLuminance(float hdr) {
    float x = max(hdr * uExposure, 0.0);
    return uAces ? ACES_FILMIC(x) : min(x, 1.0);
}
float luma(vec3 linear) {
    return sqrt(toneMapLuminance(dot(linear, kLumaWeights)));
}

// The frame's HDR colour with this pixel's particle layer over it.
vec3 layered(vec3 hdr) {
    return uLayered ? pixelLayer.rgb + (1.0 - pixelLayer.a) * hdr : hdr;
}

vec3 at(vec2 uv) {
    return toneMap(layered(texture(uHdr, uv).rgb));
}

// Luma of the tone-mapped pixel `offset` from `pixel`, clamped to the frame.
float lumaAt(ivec2 pixel, ivec2 offset) {
    ivec2 p = clamp(pixel + offset, ivec2(0), textureSize(uHdr, 0) - 1);
    return luma(layered(texelFetch(uHdr, p, 0).rgb));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 hdr = texelFetch(uHdr, pixel, 0).rgb;
    if (uLayered) {
        pixelLayer = texture(uLayer, gl_FragCoord.xy * uTexel) * uLayerTint;
    }
    vec3 centre = toneMap(layered(hdr));
    if (!uFxaa) {
        fragColour = vec4(centre, 1.0);
        return;
    }
    float lM = luma(layered(hdr));
    float lNW = lumaAt(pixel, ivec2(-1, -1));
    float lNE = lumaAt(pixel, ivec2(1, -1));
    float lSW = lumaAt(pixel, ivec2(-1, 1));
    float lSE = lumaAt(pixel, ivec2(1, 1));
    float lMin = min(lM, min(min(lNW, lNE), min(lSW, lSE)));
    float lMax = max(lM, max(max(lNW, lNE), max(lSW, lSE)));
    // Flat areas (most of a frame) keep their pixel: the rest of the work is for edges only.
    if (lMax - lMin < max(0.0312, lMax * 0.125)) {
        fragColour = vec4(centre, 1.0);
        return;
    }
    const float kReduceMul = 1.0 / 8.0;
    const float kReduceMin = 1.0 / 128.0;
    const float kSpanMax = 8.0;
    vec2 uv = gl_FragCoord.xy * uTexel;
    vec2 dir = vec2(-((lNW + lNE) - (lSW + lSE)), (lNW + lSW) - (lNE + lSE));
    float reduce = max((lNW + lNE + lSW + lSE) * 0.25 * kReduceMul, kReduceMin);
    float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2(-kSpanMax), vec2(kSpanMax)) * uTexel;
    vec3 a = 0.5 * (at(uv + dir * (1.0 / 3.0 - 0.5)) + at(uv + dir * (2.0 / 3.0 - 0.5)));
    vec3 b = a * 0.5 + 0.25 * (at(uv - dir * 0.5) + at(uv + dir * 0.5));
    float lB = sqrt(dot(b, kLumaWeights));
    fragColour = vec4(lB < lMin || lB > lMax ? a : b, 1.0);
}
