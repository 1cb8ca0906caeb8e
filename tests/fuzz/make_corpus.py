#!/usr/bin/env python3
"""Writes the seed corpus in tests/fuzz/corpus/<target>/ (docs/fuzzing.md).

Everything is made here with the Python standard library, so the corpus is reproducible:
    python3 tests/fuzz/make_corpus.py [--demo build/debug/demo/terrain-demo]
With --demo, the full default configuration (terrain-demo --print-config) is added to the JSON
corpus too. Existing files of the same name are overwritten; other files are left alone, so
inputs added by hand (crash reproducers, say) stay.
"""
import argparse
import math
import pathlib
import struct
import subprocess
import zlib

HERE = pathlib.Path(__file__).resolve().parent
CORPUS = HERE / "corpus"


def write(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def ramp(w, h, top):
    """A w x h diagonal ramp 0..top, row-major."""
    span = max(w + h - 2, 1)
    return [round(top * (x + y) / span) for y in range(h) for x in range(w)]


# --- PNG ---------------------------------------------------------------------------------------
def png_chunk(kind, payload):
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(
        ">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)


def png(w, h, depth, colour, samples, palette=None, ihdr_size=None):
    """samples: row-major channel values (channels interleaved) of the given bit depth."""
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    fmt = ">H" if depth == 16 else ">B"
    rows = b""
    for y in range(h):
        row = samples[y * w * channels:(y + 1) * w * channels]
        rows += b"\0" + b"".join(struct.pack(fmt, v) for v in row)
        iw, ih = ihdr_size or (w, h)
    out = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", iw, ih, depth, colour, 0, 0, 0))
    if palette:
        out += png_chunk(b"PLTE", b"".join(bytes(c) for c in palette))
    return out + png_chunk(b"IDAT", zlib.compress(rows, 9)) + png_chunk(b"IEND", b"")


# --- TIFF (uncompressed strips, one strip) ------------------------------------------------------
def tiff(w, h, bits, sample_format, samples, big_endian=False, channels=1):
    e = ">" if big_endian else "<"
    code = {(8, 1): "B", (16, 1): "H", (32, 3): "f", (32, 1): "I", (16, 2): "h"}[(bits, sample_format)]
    pixels = b"".join(struct.pack(e + code, v) for v in samples)
    entries = [  # tag, type, count, value (SHORT = 3, LONG = 4)
        (256, 4, 1, w), (257, 4, 1, h), (258, 3, 1, bits), (259, 3, 1, 1), (262, 3, 1, 1),
        (273, 4, 1, 0), (277, 3, 1, channels), (278, 4, 1, h), (279, 4, 1, len(pixels)),
        (284, 3, 1, 1), (339, 3, 1, sample_format)]
    ifd_offset = 8
    ifd = struct.pack(e + "H", len(entries))
    data_offset = ifd_offset + 2 + 12 * len(entries) + 4
    for tag, kind, count, value in entries:
        if tag == 273:
            value = data_offset
        if kind == 3:
            ifd += struct.pack(e + "HHIHH", tag, kind, count, value, 0)
        else:
            ifd += struct.pack(e + "HHII", tag, kind, count, value)
    ifd += struct.pack(e + "I", 0)
    head = (b"MM\0*" if big_endian else b"II*\0") + struct.pack(e + "I", ifd_offset)
    return head + ifd + pixels


# --- BMP ---------------------------------------------------------------------------------------
def bmp8(w, h, samples, top_down=False):
    """8-bit paletted grey, the reference engine's heightmap.bmp format."""
    stride = (w + 3) & ~3
    rows = [bytes(samples[y * w:(y + 1) * w]) + b"\0" * (stride - w) for y in range(h)]
    pixels = b"".join(rows if top_down else reversed(rows))
    palette = b"".join(bytes((i, i, i, 0)) for i in range(256))
    offset = 14 + 40 + len(palette)
    info = struct.pack("<IiiHHIIiiII", 40, w, -h if top_down else h, 1, 8, 0, len(pixels), 2835, 2835, 256, 0)
    return b"BM" + struct.pack("<IHHI", offset + len(pixels), 0, 0, offset) + info + palette + pixels


def bmp24(w, h, samples):
    stride = (w * 3 + 3) & ~3
    rows = [b"".join(bytes((v, v, v)) for v in samples[y * w:(y + 1) * w]) for y in range(h)]
    pixels = b"".join(r + b"\0" * (stride - len(r)) for r in reversed(rows))
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
    return b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54) + info + pixels


# --- PFM / PGM ---------------------------------------------------------------------------------
def pfm(w, h, values, colour=False, big_endian=False):
    e = ">" if big_endian else "<"
    scale = b"1.0" if big_endian else b"-1.0"
    head = (b"PF" if colour else b"Pf") + b"\n%d %d\n" % (w, h) + scale + b"\n"
    return head + b"".join(struct.pack(e + "f", v) for v in values)


def pgm(w, h, maxval, samples):
    fmt = ">H" if maxval > 255 else ">B"
    return b"P5\n%d %d\n%d\n" % (w, h, maxval) + b"".join(struct.pack(fmt, v) for v in samples)


# --- OpenEXR (scanline, no compression, one FLOAT or HALF channel "Y") -------------------------
def exr(w, h, values, half=False):
    def attr(name, kind, payload):
        return name + b"\0" + kind + b"\0" + struct.pack("<I", len(payload)) + payload

    pixel_type = 1 if half else 2
    channels = b"Y\0" + struct.pack("<iBBBBii", pixel_type, 0, 0, 0, 0, 1, 1) + b"\0"
    box = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<I", 2) + attr(b"channels", b"chlist", channels)
              + attr(b"compression", b"compression", b"\0") + attr(b"dataWindow", b"box2i", box)
              + attr(b"displayWindow", b"box2i", box) + attr(b"lineOrder", b"lineOrder", b"\0")
              + attr(b"pixelAspectRatio", b"float", struct.pack("<f", 1.0))
              + attr(b"screenWindowCenter", b"v2f", struct.pack("<ff", 0, 0))
              + attr(b"screenWindowWidth", b"float", struct.pack("<f", 1.0)) + b"\0")
    code = "<e" if half else "<f"
    lines = [b"".join(struct.pack(code, values[y * w + x]) for x in range(w)) for y in range(h)]
    table_end = len(header) + 8 * h
    offsets, blocks, at = [], b"", table_end
    for y, line in enumerate(lines):
        block = struct.pack("<ii", y, len(line)) + line
        offsets.append(at)
        blocks += block
        at += len(block)
    return header + b"".join(struct.pack("<Q", o) for o in offsets) + blocks


def images():
    t = "fuzz_heightfield_image"
    g8 = ramp(4, 4, 255)
    g16 = ramp(4, 4, 65535)
    big16 = ramp(32, 32, 65535)
    heights = [math.sin(x * 0.7) * 2.0 + y * 0.25 - 1.0 for y in range(4) for x in range(4)]
    entries = {
        "png-u8-grey-4x4.png": png(4, 4, 8, 0, g8),
        "png-u16-grey-4x4.png": png(4, 4, 16, 0, g16),
        "png-u16-grey-32x32.png": png(32, 32, 16, 0, big16),
        "png-u8-rgb-3x3.png": png(3, 3, 8, 2, [v for v in ramp(3, 3, 255) for _ in range(3)]),
        "png-u8-rgba-2x2.png": png(2, 2, 8, 6, [10, 20, 30, 255, 40, 50, 60, 128, 70, 80, 90, 0, 1, 2, 3, 4]),
        "png-u8-grey-alpha-2x2.png": png(2, 2, 8, 4, [0, 255, 100, 255, 200, 0, 255, 255]),
        "png-u16-rgb-2x2.png": png(2, 2, 16, 2, [0, 1, 2, 30000, 30001, 30002, 65535, 0, 0, 9, 9, 9]),
        "png-u8-palette-3x2.png": png(3, 2, 8, 3, [0, 1, 2, 2, 1, 0], palette=[(0, 0, 0), (128, 128, 128), (255, 255, 255)]),
        "png-u8-flat-3x3.png": png(3, 3, 8, 0, [77] * 9),
        "png-u8-too-small-1x4.png": png(1, 4, 8, 0, [1, 2, 3, 4]),
        "png-u8-single-1x1.png": png(1, 1, 8, 0, [9]),
        "png-claims-100000x100000.png": png(2, 2, 8, 0, [1, 2, 3, 4], ihdr_size=(100000, 100000)),
        "tif-u8-4x4.tif": tiff(4, 4, 8, 1, g8),
        "tif-u16-4x4.tif": tiff(4, 4, 16, 1, g16),
        "tif-u16-4x4-big-endian.tif": tiff(4, 4, 16, 1, g16, big_endian=True),
        "tif-f32-4x4.tif": tiff(4, 4, 32, 3, heights),
        "tif-f32-nan-2x2.tif": tiff(2, 2, 32, 3, [0.0, float("nan"), 1.0, 2.0]),
        "tif-f32-huge-2x2.tif": tiff(2, 2, 32, 3, [3.0e38, -3.0e38, 0.0, 1.0]),
        "tif-u32-2x2.tif": tiff(2, 2, 32, 1, [0, 1, 70000, 4294967295]),
        "tif-s16-2x2.tif": tiff(2, 2, 16, 2, [-32768, -1, 0, 32767]),
        "bmp-u8-palette-4x4.bmp": bmp8(4, 4, g8),
        "bmp-u8-palette-5x3-top-down.bmp": bmp8(5, 3, ramp(5, 3, 255), top_down=True),
        "bmp-rgb-3x2.bmp": bmp24(3, 2, ramp(3, 2, 255)),
        "pfm-grey-4x4.pfm": pfm(4, 4, heights),
        "pfm-grey-3x2-big-endian.pfm": pfm(3, 2, [0.0, 0.5, 1.0, 1.5, 2.0, 2.5], big_endian=True),
        "pfm-rgb-2x2.pfm": pfm(2, 2, [0.1 * i for i in range(12)], colour=True),
        "pfm-inf-2x2.pfm": pfm(2, 2, [0.0, float("inf"), 1.0, 2.0]),
        # A hole filled from neighbours near FLT_MAX: the float mean overflowed (a finding).
        "pfm-nan-hole-huge-3x3.pfm": pfm(3, 3, [3.0e38] * 4 + [float("nan")] + [3.0e38] * 4),
        "pgm-u8-4x4.pgm": pgm(4, 4, 255, g8),
        "pgm-u16-4x4.pgm": pgm(4, 4, 65535, g16),
        "exr-f32-4x4.exr": exr(4, 4, heights),
        "exr-f16-3x3.exr": exr(3, 3, [0.25 * i for i in range(9)], half=True),
    }
    for name, data in entries.items():
        write(t, name, data)
    # Truncated copies: inside the header, halfway, and 5 bytes short of the end.
    for name in ["png-u16-grey-32x32.png", "tif-u16-4x4.tif", "bmp-u8-palette-4x4.bmp",
                 "pfm-grey-4x4.pfm", "exr-f32-4x4.exr", "pgm-u16-4x4.pgm"]:
        data = entries[name]
        stem, ext = name.rsplit(".", 1)
        write(t, f"{stem}-cut-header.{ext}", data[:min(20, len(data) // 3)])
        write(t, f"{stem}-cut-half.{ext}", data[:len(data) // 2 + 3])
        write(t, f"{stem}-cut-end.{ext}", data[:-5])
    bad_crc = bytearray(entries["png-u8-grey-4x4.png"])
    bad_crc[29] ^= 0xFF  # the IHDR CRC
    write(t, "png-bad-ihdr-crc.png", bytes(bad_crc))
    write(t, "not-an-image.txt", b"this is not an image\n")


def configs(demo):
    t = "fuzz_scene_json"
    entries = {
        "empty-object.json": "{}",
        "water-grid.json": '{"water": {"grid": 64}}',
        "camera.json": '{"camera": {"position": [1.5, 2, -3], "yaw": 50, "pitch": -20, "fov": 60}}',
        "light-point.json": '{"light": {"directional": false, "position": [0, 4, 0], "colour": [1, 0.8, 0.6]}}',
        "terrain-heightmap.json": '{"terrain": {"heightmap": "maps/island.png", "heightfield": {"normalize": true, "normalizedLow": -1, "normalizedHigh": 3}}}',
        "terrain-absolute-paths.json": '{"terrain": {"heightmap": "/data/h.png", "colourTexture": "/data/c.png", "detailTexture": "d.png"}}',
        "heightfield-offset.json": '{"terrain": {"heightfield": {"offset": -2.4, "verticalScale": 0.01, "maxBytes": 1048576}}}',
        "heightfield-offset-null.json": '{"terrain": {"heightfield": {"offset": null}}}',
        "island.json": '{"terrain": {"island": {"width": 65, "height": 33, "seed": 4294967295, "octaves": 5}}}',
        "waves.json": '{"water": {"waves": [{"amplitude": 0.5, "wavelength": 20}, {"amplitude": 0.2, "direction": [0, 1], "wavelength": 7}]}}',
        "waves-empty.json": '{"water": {"waves": []}}',
        "skybox-faces.json": '{"skybox": {"faces": ["px.bmp", "nx.bmp", "py.bmp", "ny.bmp", "pz.bmp", "nz.bmp"]}}',
        "skybox-panorama.json": '{"skybox": {"panorama": "sky.hdr", "sunAngularRadius": 0.05}}',
        "shadow-reflection.json": '{"shadow": {"enabled": false, "resolution": 512}, "reflection": {"width": 320, "height": 240}}',
        "clear-colour.json": '{"clearColour": [0.1, 0.2, 0.3]}',
        "float-extremes.json": '{"camera": {"position": [3.4028234663852886e38, -1e-45, 0]}}',
        "float-too-big.json": '{"camera": {"yaw": 1e39}}',
        "unknown-key.json": '{"water": {"gird": 3}}',
        "wrong-type.json": '{"water": {"grid": "many"}}',
        "not-whole.json": '{"water": {"grid": 2.5}}',
        "zero-grid.json": '{"water": {"grid": 0}}',
        "huge-grid.json": '{"water": {"grid": 1000000000}}',
        "negative-speed.json": '{"camera": {"maxSpeed": -1}}',
        "short-vector.json": '{"camera": {"position": [1, 2]}}',
        "wave-bad-steepness.json": '{"water": {"waves": [{"steepness": 3}]}}',
        "water-not-object.json": '{"water": 5}',
        "top-level-array.json": "[1, 2, 3]",
        "broken.json": '{"water": {',
        "unicode-path.json": '{"terrain": {"heightmap": "h\\u00e9ight\\ud83d\\uddfa.png"}}',
        "negative-unsigned.json": '{"terrain": {"island": {"seed": -1}}}',
        "deep-nesting.json": '{"water": ' + "[" * 200 + "]" * 200 + "}",
    }
    for name, text in entries.items():
        write(t, name, text + "\n")
    if demo:
        text = subprocess.run([demo, "--print-config"], check=True, capture_output=True, text=True).stdout
        write(t, "default-full.json", text)


def arguments():
    # One argument per line, as the CLI fuzzers split their input. From tests/cli/demo_cli.sh
    # and tests/cpu/ExportOptionsTest.cpp, valid and invalid.
    demo = {
        "headless-stats.txt": ["--headless", "--backend", "egl", "--frames", "3", "--size", "160x120", "--screenshot", "out.png", "--stats"],
        "bogus.txt": ["--bogus"],
        "bad-size.txt": ["--headless", "--size", "0x10", "--screenshot", "bad1.png"],
        "bad-camera.txt": ["--headless", "--camera", "1,2,3", "--screenshot", "bad2.png"],
        "camera.txt": ["--camera", "-3,3,-3,45,-10", "--time", "2.5"],
        "heightmap.txt": ["--headless", "--backend", "osmesa", "--heightmap", "none.png", "--screenshot", "bad3.png"],
        "config.txt": ["--headless", "--config", "none.json", "--screenshot", "bad4.png"],
        "bad-set-key.txt": ["--headless", "--set", "water.gird=3"],
        "bad-set-value.txt": ["--headless", "--set", "water.grid=0"],
        "screenshot-not-png.txt": ["--headless", "--screenshot", "x.jpg"],
        "print-config.txt": ["--print-config", "--set", "water.grid=64", "--set", "camera.yaw=50"],
        "set-waves.txt": ["--set", 'water.waves=[{"amplitude":0.5,"wavelength":20}]', "--set", "terrain.heightmap=island.png"],
        "set-bare-word.txt": ["--set", "skybox.panorama=sky.hdr", "--set", "terrain.island.seed=7"],
        "path.txt": ["--headless", "--size", "64x48", "--frames", "5", "--path", "path.txt", "--screenshot", "path.png"],
        "record-debug-view.txt": ["--record", "cam.txt", "--debug-view", "lod"],
        "debug-view-bad.txt": ["--debug-view", "normals"],
        "missing-value.txt": ["--frames"],
        "frames-range.txt": ["--frames", "100000001"],
        "help.txt": ["--help"],
    }
    export = {
        "plain.txt": ["--set", "terrain.island.width=65", "--out", "plain.glb"],
        "water.txt": ["--set", "terrain.island.width=65", "--water", "--time", "3.5", "--set", "water.grid=60", "--out", "water.gltf"],
        "quantized.txt": ["--quantize", "--out", "quantized.glb"],
        "max-error.txt": ["--max-error", "0.02", "--out", "simplified.glb"],
        "max-triangles.txt": ["--max-triangles", "5000", "--water", "--out", "s.gltf"],
        "lod.txt": ["--lod", "2", "--water", "--out", "lod.glb"],
        "region.txt": ["--region", "2,3,9.5,8", "--out", "region.gltf"],
        "region-bad.txt": ["--region", "-5,0,1,1", "--out", "plain.glb"],
        "region-inverted.txt": ["--region", "5,0,1,1", "--out", "plain.glb"],
        "untextured.txt": ["--no-textures", "--quantize", "--water", "--out", "u.GLTF"],
        "heightmap.txt": ["--heightmap", "h.png", "--out", "h.glb"],
        "config-and-heightmap.txt": ["--config", "c.json", "--heightmap", "h.png", "--out", "x.glb"],
        "two-detail-flags.txt": ["--lod", "1", "--max-error", "0.1", "--out", "x.glb"],
        "no-out.txt": ["--water"],
        "bad-extension.txt": ["--out", "x.obj"],
        "bad-set.txt": ["--set", "water.grid=0", "--out", "plain.glb"],
        "frobnicate.txt": ["--frobnicate"],
        "help.txt": ["--help"],
        "tiles.txt": ["--heightmap", "dem.tif", "--tiles", "out", "--water"],
        "tiles-quantized-mesh.txt": ["--tiles", "out", "--format", "quantized-mesh", "--max-level", "7"],
        "tiles-shard.txt": ["--tiles", "out", "--shard", "2/5", "--max-error", "1.5", "--compress"],
        "tiles-shard-bad.txt": ["--tiles", "out", "--shard", "3/2"],
        "tiles-shard-slash.txt": ["--tiles=out", "--shard=0/"],
        "tiles-and-out.txt": ["--tiles", "out", "--out", "x.glb"],
        "tiles-lod.txt": ["--tiles", "out", "--lod", "2"],
        "tiles-format-bad.txt": ["--tiles", "out", "--format", "kml"],
        "format-without-tiles.txt": ["--out", "x.glb", "--format", "3dtiles"],
    }
    for name, args in demo.items():
        write("fuzz_demo_cli", name, "\n".join(args) + "\n")
    for name, args in export.items():
        write("fuzz_export_cli", name, "\n".join(args) + "\n")


def key_paths(value, prefix=""):
    """Every dotted key path of a JSON object, as --set takes them."""
    if isinstance(value, dict):
        for key, inner in value.items():
            path = f"{prefix}.{key}" if prefix else key
            yield path
            yield from key_paths(inner, path)


def dictionaries():
    """libFuzzer dictionaries (tests/fuzz/<target>.dict): the words the parsers look for."""
    import json

    def dump(target, words):
        lines = ['"' + w.replace("\\", "\\\\").replace('"', '\\"') + '"' for w in sorted(set(words))]
        (HERE / f"{target}.dict").write_text(f"# Made by make_corpus.py; words {target} looks for.\n" + "\n".join(lines) + "\n")

    default = CORPUS / "fuzz_scene_json" / "default-full.json"
    config = json.loads(default.read_text()) if default.exists() else {}
    keys = {p.rsplit(".", 1)[-1] for p in key_paths(config)}
    dump("fuzz_scene_json", [f'"{k}":' for k in keys] + ["true", "false", "null", "uniformDisc",
                                                          "centreBiased", "[", "]", "{", "}", "1e39", "-0"])
    for target in ["fuzz_demo_cli", "fuzz_export_cli"]:
        flags = set()
        for f in (CORPUS / target).iterdir():
            flags |= {line for line in f.read_bytes().decode(errors="ignore").split("\n") if line.startswith("--")}
        dump(target, sorted(flags) + [p + "=" for p in key_paths(config)])


def gdal_rasters():
    """Seeds for fuzz_heightfield_gdal: small georeferenced rasters as GDAL writes them (gdal-bin)."""
    import shutil
    import subprocess
    import tempfile
    if shutil.which("gdal_translate") is None:
        print("gdal_translate not found: fuzz_heightfield_gdal seeds not written")
        return
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        asc = tmp / "dem.asc"
        rows = [" ".join(str((r * 7 + c * 3) % 50 - 5) for c in range(6)) for r in range(5)]
        asc.write_text("ncols 6\nnrows 5\nxllcorner 500000\nyllcorner 4000000\ncellsize 90\n"
                       "NODATA_value -9999\n" + "\n".join(rows).replace("-5", "-9999", 1) + "\n")
        write("fuzz_heightfield_gdal", "esri-ascii.asc", asc.read_bytes())
        variants = {
            "utm-float32.tif": ["-ot", "Float32", "-a_srs", "EPSG:32632"],
            "utm-int16-nodata.tif": ["-ot", "Int16", "-a_srs", "EPSG:32632", "-a_nodata", "-9999"],
            "geographic.tif": ["-ot", "Float32", "-a_srs", "EPSG:4326", "-a_ullr", "9", "45.05", "9.06", "45"],
            "south-up.tif": ["-ot", "Float32", "-a_srs", "EPSG:32632", "-a_ullr", "500000", "4000000", "500540", "4000450"],
            "feet.tif": ["-ot", "UInt16", "-a_srs", "EPSG:2227"],
            "tiled-deflate.tif": ["-ot", "Float32", "-a_srs", "EPSG:32632", "-co", "TILED=YES",
                                  "-co", "BLOCKXSIZE=16", "-co", "BLOCKYSIZE=16", "-co", "COMPRESS=DEFLATE"],
            "no-crs.tif": ["-ot", "Float32"],
        }
        for name, extra in variants.items():
            out = tmp / name
            subprocess.run(["gdal_translate", "-q", *extra, str(asc), str(out)], check=True)
            write("fuzz_heightfield_gdal", name, out.read_bytes())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--demo", help="terrain-demo, for the full default configuration")
    options = parser.parse_args()
    images()
    configs(options.demo)
    arguments()
    gdal_rasters()
    dictionaries()


if __name__ == "__main__":
    main()
