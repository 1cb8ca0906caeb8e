#!/usr/bin/env bash
# Builds the tsan preset (ThreadSanitizer, warnings as errors, -O1 and line tables only) and runs
# the CPU tests whose code runs threads, built alone as terrain_threaded_tests: heightfield
# loading and the island generator's rows (HeightfieldTest, GdalHeightfield), the height tile
# sources and cache (HeightTileSource, HeightTileCache), the terrain mesh's parallel build
# (TerrainMesh*), the layer maps, one thread a layer (TerrainLayerMaps*), the glTF export's chunk
# workers (GltfExportTest) and the tiled export's tile workers (TileExport, its four slowest
# pyramids left out: under TSan they take minutes and run the same workers as the others; and its
# two forking tests, below; TileExportFromSource, whose workers read a tile source at once, its
# two whole-pyramid tests left out likewise); then the GL tests of the streamed terrain and of
# Scene (below). Any
# report fails the run. Extra arguments go to the test binaries (e.g. --gtest_filter=TileExport.*).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_packages
configure_and_build tsan terrain_threaded_tests terrain_threaded_gl_tests
cd "$ROOT"
filter='HeightfieldTest.*:HeightTileSource.*:HeightTileCache.*:GdalHeightfield.*:TerrainMesh*:TerrainLayerMaps*:GltfExportTest.*:TileExport.*'
filter+=':TileExportFromSource.*'
slow='TileExport.EveryLevelsMeasuredErrorIsWithinWhatItAnnounces:TileExport.QuantizedMeshLayerListsWhatIsWritten'
slow+=':TileExport.ThreeDTilesPyramidHasAnIndexSubtreesAndATileForEveryAvailableContent'
slow+=':TileExport.ShardsTogetherWriteExactlyWhatOneRunWrites'
slow+=':TileExportFromSource.TheFinestTilesAreTheInMemoryExportsByteForByte'
slow+=':TileExportFromSource.ARasterOverTheMemoryLimitExportsWithinEveryLevelsAnnouncedError'
# The tiled export's two full-disk tests fork a child under a file-size limit whose export starts
# worker threads: TSan's runtime cannot follow threads started after a fork of a threaded
# process (it dies, or loses track of thread ids). The same workers are checked by the other
# TileExport tests.
slow+=':TileExport.AFullDiskPartWayLeavesNoIndex:TileExport.AFailedExportIntoAnExistingFolderLeavesWhatWasThere'
# halt_on_error: the first race ends the test program with a failure. Suppressions, each
# explained, are in tests/sanitizers/tsan.supp.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/tests/sanitizers/tsan.supp"
build/tsan/tests/terrain_threaded_tests --gtest_filter="$filter-$slow" "$@"
# The GL tests whose scenes run threads beside the GL thread: the streamed terrain's tile workers
# (StreamingGLTest) and Scene's heightfield load (SceneGLTest), on both headless back-ends. Mesa's
# own threads are not ours (tests/sanitizers/tsan.supp).
for backend in egl osmesa; do
    TERRAIN_GL_BACKEND=$backend build/tsan/tests/terrain_threaded_gl_tests --gtest_brief=1 "$@"
done
