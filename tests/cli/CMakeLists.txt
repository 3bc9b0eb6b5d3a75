# CLI tests: the real binary, checked for exit code and message.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(CLI $<TARGET_FILE:spectramap-cli>)
set(DATA ${SPECTRAMAP_SHARED_DATA_DIR})
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${WORK})

function(cli_test name exit_code regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${exit_code} ${regex} -- ${ARGN})
endfunction()

cli_test(usage 2 "Commands:" ${CLI})
cli_test(unknown-command 2 "unknown command" ${CLI} frobnicate)
cli_test(info-missing-file 1 "/nonexistent/cube.img: no such file" ${CLI} info /nonexistent/cube.img)
cli_test(info-no-file 2 "exactly one file" ${CLI} info)
cli_test(render-missing-option 2 "missing required option --out" ${CLI} render --cube x.img)
cli_test(demo-data-bad-size 2 "size" ${CLI} demo-data --out ${WORK}/bad --size 0x10)
cli_test(demo-data-small 0 "flight.json" ${CLI} demo-data --out ${WORK}/demo --frames 2 --size 48x48 --bands 40)
# Tests that read what another wrote require its fixture: ctest -R runs the writer first, and skips the
# readers when it fails (DEPENDS only ordered them, and ran them on missing files).
set_tests_properties(cli.demo-data-small PROPERTIES FIXTURES_SETUP demo_flight)
cli_test(info-demo-frame 0 "\"bands\": 40" ${CLI} info --json ${WORK}/demo/frames/frame_000.img)
set_tests_properties(cli.info-demo-frame PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(plugins-json 0 "\"id\": \"classifiers.sam\"" ${CLI} plugins --json)
cli_test(plugins-text 0 "classifiers.sid +1.0.0 +classifier +loaded" ${CLI} plugins)
cli_test(classify-demo 0 "crop +[0-9]+ px" ${CLI} classify --cube ${WORK}/demo/frames/frame_000.img
         --library ${WORK}/demo/library.json --measure sam --threshold 14deg --out ${WORK}/demo_labels.tif
         --scores ${WORK}/demo_scores.tif)
cli_test(classify-bad-measure 2 "unknown measure" ${CLI} classify --cube a --library b --out c --measure cosine)
# Classifiers by plugin id (--measure NAME is short for --classifier classifiers.NAME), in every command.
cli_test(classify-by-plugin-id 0 "^sid, threshold [0-9.]+ nats: 48 x 48 px" ${CLI} classify
         --cube ${WORK}/demo/frames/frame_000.img --library ${WORK}/demo/library.json --classifier classifiers.sid
         --out ${WORK}/demo_labels_sid.tif)
set_tests_properties(cli.classify-by-plugin-id PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(classify-unknown-classifier 2
         "no classifier plugin \"classifiers.cosine\" for --classifier [(]loaded: classifiers.euclidean, classifiers.sam"
         ${CLI} classify --cube a --library b --out c --classifier classifiers.cosine)
cli_test(classify-classifier-and-measure 2 "give --classifier or --measure, not both" ${CLI} classify --cube a
         --library b --out c --classifier classifiers.sam --measure sid)
cli_test(evaluate-by-plugin-id 0 "\"classifier\": \"classifiers.scm\"" ${CLI} evaluate
         --cube ${WORK}/demo/frames/frame_000.img --truth ${WORK}/demo_labels.tif --classifier classifiers.scm --json)
set_tests_properties(cli.evaluate-by-plugin-id PROPERTIES FIXTURES_REQUIRED demo_labels)
cli_test(bench-by-plugin-id 0 "\"classifier\": \"classifiers.scm\"" ${CLI} bench --size 16x16x8 --classes 2
         --repeat 1 --no-stages --classifiers classifiers.scm --json)
cli_test(bench-kernel-named-by-plugin 0 "kernel: sam (generic|avx2|avx512)" ${CLI} bench --size 16x16x8
         --classes 2 --repeat 1 --no-stages --measures sam)
# The roofline: the frame's stream time, the peaks, and each classification against them (uint8: the int16 kernel).
cli_test(bench-roofline-stream 0 "roofline \\([0-9]+ threads\\): streaming the [0-9]+ MB frame takes [0-9.]+ ms \\([0-9.]+ GB/s\\). peak [0-9.]+ G float FMA lanes/s, [0-9.]+ G int16 multiply-adds/s"
         ${CLI} bench --size 64x64x20 --classes 2 --repeat 1 --no-stages --measures sam --roofline)
cli_test(bench-roofline-share 0 "roofline sam, 2 classes: [0-9.]+ ms = [0-9.]+ x the stream time. [0-9.]+ G multiply-adds/s = [0-9]+ % of the (int16|float FMA) peak"
         ${CLI} bench --size 64x64x20 --classes 2 --repeat 1 --no-stages --measures sam --roofline)
# The textured scene: its own five materials, the plugin's default threshold, accuracy against its truth.
cli_test(bench-textured-scene 0 "sam, 5 classes: [0-9]+ regions, [0-9]+ after the area filter \\(0.1 m\\^2\\).{2}accuracy against the truth: classified [0-9.]+ %"
         ${CLI} bench --scene textured --size 400x400x24 --classifiers classifiers.sam --repeat 1)
cli_test(bench-unknown-scene 2 "--scene is random or textured" ${CLI} bench --scene meadow)
# A calibrated frame: folded into the similarity classifiers, and (--calibration-pass) the pass over the frame.
cli_test(bench-calibrated 0 "classification_calibrated +sid +2 classes +64x64x20 .*median +[0-9.]+ ms"
         ${CLI} bench --size 64x64x20 --classes 2 --repeat 1 --no-stages --measures sam,sid --calibrated)
cli_test(bench-calibration-pass 0 "classification_calibration_pass +sam +2 classes +64x64x20 .*median +[0-9.]+ ms"
         ${CLI} bench --size 64x64x20 --classes 2 --repeat 1 --no-stages --measures sam --calibrated
         --calibration-pass)
cli_test(bench-calibration-pass-alone 2 "--calibration-pass goes with --calibrated" ${CLI} bench
         --calibration-pass)
cli_test(demo-data-textured 0 "library library.json \\(5 classes\\)" ${CLI} demo-data --texture --out ${WORK}/demo-textured
         --frames 2 --size 64x64 --bands 20)
# The raw flight: exposures, the cloud over the middle third (frame 1 of 3), the dark cube and panels file.
cli_test(demo-data-raw 0 "raw counts: integration [0-9.]+-12.0 ms, cloud over frames 1. dark cube dark.img, panels panels.json. 0 samples saturated"
         ${CLI} demo-data --raw --texture --out ${WORK}/demo-raw --frames 3 --size 48x48 --bands 30)
set_tests_properties(cli.demo-data-raw PROPERTIES FIXTURES_SETUP demo_raw_flight)
cli_test(demo-data-raw-dark 0 "\"sample_type\": \"uint8\"" ${CLI} info --json ${WORK}/demo-raw/dark.img)
set_tests_properties(cli.demo-data-raw-dark PROPERTIES FIXTURES_REQUIRED demo_raw_flight)
cli_test(demo-data-raw-too-small 2 "raw frames must be at least 32 x 32 pixels" ${CLI} demo-data --raw
         --out ${WORK}/bad-raw --size 24x24)
# Issue 19's story on the default raw flight: calibrate it from its panels (the first frame's fit the line,
# every later frame's measure its light: the cloud) and dark cube, then the reflectance library classifies it (no threshold: 8-bit water is too noisy for the default one) at >= 0.95 against the
# truth, and the uncalibrated flight far lower.
cli_test(demo-raw-story-data 0 "cloud over frames 2, 3" ${CLI} demo-data --raw --out ${WORK}/demo-raw-story)
set_tests_properties(cli.demo-raw-story-data PROPERTIES FIXTURES_SETUP demo_raw_story)
cli_test(demo-raw-story-calibrate 0 "empirical-line from panel \"white A, frame 0\" [(]frame 0[)], panel \"grey A, frame 0\" [(]frame 0[)]. light measured on the panels of frame 1, 2, 3, 4, 5"
         ${CLI} calibrate --flight ${WORK}/demo-raw-story --panels ${WORK}/demo-raw-story/panels.json
         --dark ${WORK}/demo-raw-story/dark.img --out ${WORK}/demo-raw-story/calibrated.json)
set_tests_properties(cli.demo-raw-story-calibrate PROPERTIES FIXTURES_REQUIRED demo_raw_story
                     FIXTURES_SETUP demo_raw_calibrated)
cli_test(demo-raw-story-process 0 "6 of 6 frames" ${CLI} process --flight ${WORK}/demo-raw-story/calibrated.json
         --measure sam --threshold 100 --out ${WORK}/demo-raw-story/calibrated_map.gpkg)
set_tests_properties(cli.demo-raw-story-process PROPERTIES FIXTURES_REQUIRED demo_raw_calibrated
                     FIXTURES_SETUP demo_raw_calibrated_map)
cli_test(demo-raw-story-accuracy 0 "accuracy 0[.]9[5-9][0-9] over" ${CLI} evaluate-map
         --map ${WORK}/demo-raw-story/calibrated_map.gpkg --truth ${WORK}/demo-raw-story/truth.tif)
set_tests_properties(cli.demo-raw-story-accuracy PROPERTIES FIXTURES_REQUIRED demo_raw_calibrated_map)
cli_test(demo-raw-story-process-raw 0 "6 of 6 frames" ${CLI} process --flight ${WORK}/demo-raw-story
         --measure sam --threshold 100 --out ${WORK}/demo-raw-story/raw_map.gpkg)
set_tests_properties(cli.demo-raw-story-process-raw PROPERTIES FIXTURES_REQUIRED demo_raw_story
                     FIXTURES_SETUP demo_raw_raw_map)
cli_test(demo-raw-story-accuracy-raw 0 "accuracy 0[.][0-2][0-9]* over" ${CLI} evaluate-map
         --map ${WORK}/demo-raw-story/raw_map.gpkg --truth ${WORK}/demo-raw-story/truth.tif)
set_tests_properties(cli.demo-raw-story-accuracy-raw PROPERTIES FIXTURES_REQUIRED demo_raw_raw_map)
cli_test(bench-unknown-measure 2 "unknown measure \"cosine\" for --measures" ${CLI} bench --measures sam,cosine)
cli_test(process-by-plugin-id 0 "2 of 2 frames, euclidean threshold" ${CLI} process --flight ${WORK}/demo
         --library ${WORK}/demo/library.json --classifier classifiers.euclidean --out ${WORK}/demo_map_euclidean.gpkg)
set_tests_properties(cli.process-by-plugin-id PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(classify-missing-cube 1 "no-such-cube.img: no such file" ${CLI} classify --cube ${WORK}/no-such-cube.img
         --library ${WORK}/demo/library.json --out ${WORK}/x.tif)
cli_test(library-pick 0 "class \"tarp\" [(]id 1, #2040ff[)]" ${CLI} library pick --cube ${WORK}/demo/frames/frame_000.img
         --pixel 5,7 --name tarp --label objects/tarp --colour "#2040ff" --library ${WORK}/picked.json)
cli_test(library-pick-outside 1 "outside" ${CLI} library pick --cube ${WORK}/demo/frames/frame_000.img
         --pixel 500,7 --name x --library ${WORK}/picked2.json)
cli_test(vectorize-demo 0 "wrote [0-9]+ polygons" ${CLI} vectorize --labels ${WORK}/demo_labels.tif --height-agl 40
         --fov-deg 35 --min-area-m2 0.1 --approx thickness --tolerance-px 1.5 --out ${WORK}/demo_polygons.gpkg
         --filtered-labels ${WORK}/demo_filtered.tif --edges ${WORK}/demo_edges.tif)
set_tests_properties(cli.vectorize-demo PROPERTIES FIXTURES_REQUIRED demo_labels)
cli_test(vectorize-bad-fov 1 "field of view" ${CLI} vectorize --labels ${WORK}/demo_labels.tif --height-agl 40
         --fov-deg 180 --out ${WORK}/bad.gpkg)
set_tests_properties(cli.vectorize-bad-fov PROPERTIES FIXTURES_REQUIRED demo_labels)
cli_test(library-no-action 2 "wants an action" ${CLI} library)
set_tests_properties(cli.classify-demo cli.classify-missing-cube cli.library-pick cli.library-pick-outside
                     PROPERTIES FIXTURES_REQUIRED demo_flight)
set_tests_properties(cli.classify-demo PROPERTIES FIXTURES_SETUP demo_labels)
# The shared data sets, each test guarded on the files it reads.
set(SALINAS ${DATA}/salinas_a/salinas_a.hdr)
set(SALINAS_GT ${DATA}/salinas_a/salinas_a_gt.hdr)
set(SAMSON ${DATA}/samson/samson.hdr)
set(SAMSON_GT ${DATA}/samson/samson_gt.hdr)
if(EXISTS ${SALINAS} AND EXISTS ${SALINAS_GT})
  cli_test(library-from-labels-salinas 0 "Lettuce_romaine_7wk +799 pixels" ${CLI} library from-labels
           --cube ${SALINAS} --labels ${SALINAS_GT} --out ${WORK}/salinas.json)
  set_tests_properties(cli.library-from-labels-salinas PROPERTIES FIXTURES_SETUP salinas_library)
  cli_test(classify-salinas 0 "Brocoli_green_weeds_1 +[0-9]+ px" ${CLI} classify --cube ${SALINAS}
           --library ${WORK}/salinas.json --measure sid --out ${WORK}/salinas_sid.tif)
  set_tests_properties(cli.classify-salinas PROPERTIES FIXTURES_REQUIRED salinas_library
                       FIXTURES_SETUP salinas_labels)
endif()
if(EXISTS ${SALINAS})
  cli_test(info-salinas-json 0 "\"sample_type\": \"int16\"" ${CLI} info --json ${SALINAS})
endif()
if(EXISTS ${DATA}/envi_speclib/library_berlin.sli)
  cli_test(library-list-berlin 0 "75 +bitumen|red clay tile 1" ${CLI} library list ${DATA}/envi_speclib/library_berlin.sli)
endif()
if(EXISTS ${DATA}/samson/samson.img)
  cli_test(info-samson 0 "156 bands" ${CLI} info ${DATA}/samson/samson.img)
  cli_test(render-samson 0 "wrote" ${CLI} render --cube ${DATA}/samson/samson.img --out ${WORK}/samson.png)
endif()

# The install layout: bin/, lib/spectramap/plugins/, share/; the installed CLI finds its plugins by itself.
add_test(NAME cli.install-prefix COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${WORK})
set_tests_properties(cli.install-prefix PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=" RESOURCE_LOCK build_tree_install)

# The whole pipeline over the small demo flight into a stitched map (every export), then its comparison with truth.
cli_test(process-demo 0 "2 of 2 frames, sam threshold .* EPSG:32614" ${CLI} process --flight ${WORK}/demo
         --min-area-m2 0.1 --approx dp --tolerance-px 1 --out ${WORK}/demo_map.gpkg
         --shapefile ${WORK}/demo_map_shp --geojson ${WORK}/demo_map.geojson --kml ${WORK}/demo_map.kml
         --mosaic ${WORK}/demo_mosaic.tif)
set_tests_properties(cli.process-demo PROPERTIES FIXTURES_REQUIRED demo_flight FIXTURES_SETUP demo_map)
# The class mosaic is georeferenced: vectorize takes its CRS and pixel size (no height or FOV), as gdal_polygonize.
cli_test(vectorize-mosaic 0 "wrote [0-9]+ polygons to .*demo_mosaic_regions.gpkg [(]EPSG:32614, pixel 0[.]2[0-9]+ m.2[)]"
         ${CLI} vectorize --labels ${WORK}/demo_mosaic.tif --min-area-m2 0.1 --out ${WORK}/demo_mosaic_regions.gpkg)
set_tests_properties(cli.vectorize-mosaic PROPERTIES FIXTURES_REQUIRED demo_map)
cli_test(vectorize-mosaic-json 0 "\"crs\": \"EPSG:32614\"" ${CLI} vectorize --labels ${WORK}/demo_mosaic.tif
         --approx none --out ${WORK}/demo_mosaic_exact.gpkg --json)
set_tests_properties(cli.vectorize-mosaic-json PROPERTIES FIXTURES_REQUIRED demo_map)
# A frame's labels have no georeferencing: the pixel footprint must come from the height and FOV.
cli_test(vectorize-no-georeference 2 "demo_labels.tif: the raster has no georeferencing .*--height-agl and --fov-deg"
         ${CLI} vectorize --labels ${WORK}/demo_labels.tif --out ${WORK}/x.gpkg)
set_tests_properties(cli.vectorize-no-georeference PROPERTIES FIXTURES_REQUIRED demo_labels)
cli_test(process-timing-table 0 "stitching +[0-9.]+ +[0-9.]+" ${CLI} process --flight ${WORK}/demo/flight.json
         --library ${WORK}/demo/library.json --measure sid --out ${WORK}/demo_map_sid.gpkg)
set_tests_properties(cli.process-timing-table PROPERTIES FIXTURES_REQUIRED demo_flight)
# --exclude-nm reaches the frames' classifier (FrameClassifier): some bands out, then all.
cli_test(process-exclude-nm 0 "2 of 2 frames, sam threshold" ${CLI} process --flight ${WORK}/demo
         --exclude-nm 400-450,900-1000 --out ${WORK}/demo_map_exclude.gpkg)
cli_test(process-exclude-nm-every-band 1 "frame 0 [(][^()]*frame_000[.]img[)]: --exclude-nm 300-1100 leaves no band of 40 to classify with"
         ${CLI} process --flight ${WORK}/demo --exclude-nm 300-1100 --out ${WORK}/demo_map_none.gpkg)
set_tests_properties(cli.process-exclude-nm cli.process-exclude-nm-every-band PROPERTIES FIXTURES_REQUIRED demo_flight)
# --dem: a missing file, a raster that does not cover the frames (named, with the camera's place), and a DEM flat
# at the demo's take-off ground (90 m; the unit test TerrainProcess compares its map with the flat one).
cli_test(process-dem-missing 1 "missing-dem[.]tif: no such file" ${CLI} process --flight ${WORK}/demo
         --dem ${WORK}/missing-dem.tif --out ${WORK}/demo_map_dem_missing.gpkg)
set_tests_properties(cli.process-dem-missing PROPERTIES FIXTURES_REQUIRED demo_flight)
if(EXISTS ${DATA}/enmap_potsdam/labels/enmap_potsdam_tile_160_128.tif)
  cli_test(process-dem-elsewhere 1 "frame 0 [(].*frame_000[.]img[)]: the terrain [(].*enmap_potsdam_tile_160_128[.]tif[)] has no height under the camera at E [0-9]+, N [0-9]+"
           ${CLI} process --flight ${WORK}/demo --dem ${DATA}/enmap_potsdam/labels/enmap_potsdam_tile_160_128.tif
           --out ${WORK}/demo_map_dem_elsewhere.gpkg)
  set_tests_properties(cli.process-dem-elsewhere PROPERTIES FIXTURES_REQUIRED demo_flight)
endif()
find_program(GDAL_CREATE gdal_create)
if(GDAL_CREATE)
  add_test(NAME cli.dem-flat-write COMMAND ${GDAL_CREATE} -q -of GTiff -outsize 1000 1000 -bands 1 -burn 90
           -ot Float32 -a_srs EPSG:32614 -a_ullr 741000 3391800 742000 3390800 ${WORK}/demo_flat_dem.tif)
  set_tests_properties(cli.dem-flat-write PROPERTIES FIXTURES_SETUP demo_flat_dem)
  cli_test(process-dem-flat 0 "ground: DEM .*demo_flat_dem[.]tif. heights above ground from altitudeM minus the terrain"
           ${CLI} process --flight ${WORK}/demo --dem ${WORK}/demo_flat_dem.tif --out ${WORK}/demo_map_dem.gpkg)
  # The heights the DEM gave next to the flight's (the demo flies 40 m over its 90 m ground).
  cli_test(process-dem-flat-heights 0 "heights above ground from the DEM: 40[.]0[.][.]40[.]0 m [(]the flight's heightAglM: 40[.]0[.][.]40[.]0 m[)]"
           ${CLI} process --flight ${WORK}/demo --dem ${WORK}/demo_flat_dem.tif --out ${WORK}/demo_map_dem_heights.gpkg)
  set_tests_properties(cli.process-dem-flat cli.process-dem-flat-heights PROPERTIES
                       FIXTURES_REQUIRED "demo_flight;demo_flat_dem")
endif()
cli_test(process-missing-flight 1 "no-such-flight" ${CLI} process --flight ${WORK}/no-such-flight --out ${WORK}/x.gpkg)
cli_test(process-bad-approx 2 "--approx is thickness, dp or none" ${CLI} process --flight ${WORK}/demo --approx spline
         --out ${WORK}/x.gpkg)
cli_test(process-bad-heading-north 2 "--heading-north is true or grid" ${CLI} process --flight ${WORK}/demo
         --heading-north magnetic --out ${WORK}/x.gpkg)
cli_test(evaluate-map-demo 0 "\"iou\": [0-9.]+" ${CLI} evaluate-map --map ${WORK}/demo_map.gpkg
         --truth ${WORK}/demo/truth.tif --json)
set_tests_properties(cli.evaluate-map-demo PROPERTIES FIXTURES_REQUIRED demo_map)
cli_test(evaluate-map-text 0 "edge error mean [0-9.]+ m" ${CLI} evaluate-map --map ${WORK}/demo_map.gpkg
         --truth ${WORK}/demo/truth.tif)
set_tests_properties(cli.evaluate-map-text PROPERTIES FIXTURES_REQUIRED demo_map)
cli_test(process-ontology 0 "wrote .*demo_map_ttl.gpkg" ${CLI} process --flight ${WORK}/demo
         --out ${WORK}/demo_map_ttl.gpkg --ontology ${WORK}/demo_map.ttl)
set_tests_properties(cli.process-ontology PROPERTIES FIXTURES_REQUIRED demo_flight)

# evaluate: accuracy against a truth raster (confusion matrix, OA, kappa, PA/UA, F1, IoU).
cli_test(evaluate-no-input 2 "one of --labels, --cube or --frame [(]with --flight[)]" ${CLI} evaluate --truth ${WORK}/truth.tif)
cli_test(evaluate-frame-without-flight 2 "--frame names a frame of the flight: give --flight too" ${CLI} evaluate
         --frame 3 --truth ${WORK}/truth.tif)
cli_test(evaluate-missing-truth 2 "missing required option --truth" ${CLI} evaluate --labels ${WORK}/x.tif)
cli_test(evaluate-bad-references 2 "--references is mean or one-pixel" ${CLI} evaluate --cube a --truth b
         --references all)
cli_test(evaluate-deg-not-angle 2 "--threshold wants a non-negative number" ${CLI} evaluate --cube a --truth b
         --measure sid --threshold 3deg)
cli_test(evaluate-plot-needs-sweep 2 "--plot needs --sweep" ${CLI} evaluate --cube a --truth b --plot c.png)
cli_test(evaluate-bad-sweep 2 "--sweep wants FROM:TO:STEP" ${CLI} evaluate --cube a --truth b --sweep 1:0:0.1)
cli_test(evaluate-missing-labels 1 "no-such-labels.tif: no such file" ${CLI} evaluate
         --labels ${WORK}/no-such-labels.tif --truth ${WORK}/no-such-truth.tif)
if(EXISTS ${SALINAS} AND EXISTS ${SALINAS_GT})
  cli_test(evaluate-salinas-sam-mean 0 "\"overall_accuracy\": 0\\.769" ${CLI} evaluate --cube ${SALINAS}
           --truth ${SALINAS_GT} --measure sam --references mean --json)
  cli_test(evaluate-salinas-scm-text 0 "overall accuracy 0\\.729 +kappa 0\\.670" ${CLI} evaluate --cube ${SALINAS}
           --truth ${SALINAS_GT} --measure scm)
  cli_test(evaluate-salinas-one-pixel 0 "overall accuracy +0\\.[0-9]+ +0\\.[0-9]+ +0\\.8[0-9]+" ${CLI} evaluate
           --cube ${SALINAS} --truth ${SALINAS_GT} --measure euclidean --references one-pixel --draws 25 --seed 1)
  cli_test(evaluate-salinas-sweep 0 "0\\.0872665 +0\\.767 +0\\.714 +0\\.019" ${CLI} evaluate --cube ${SALINAS}
           --truth ${SALINAS_GT} --measure sam --sweep 0:10deg:1deg --csv ${WORK}/salinas_sweep.csv --plot ${WORK}/salinas_sweep.png)
  # The labels written by classify, matched to the truth by class name; unknown pixels are their own column.
  cli_test(evaluate-salinas-labels 0 "Brocoli_green_weeds_1 +389( +0){5} +2$" ${CLI} evaluate --labels ${WORK}/salinas_sid.tif
           --truth ${SALINAS_GT} --csv ${WORK}/salinas_sid_accuracy.csv)
  set_tests_properties(cli.evaluate-salinas-labels PROPERTIES FIXTURES_REQUIRED salinas_labels)
  # A truth whose class names differ: a clear error listing both sides.
  file(READ ${SALINAS_GT} SALINAS_GT_HEADER)
  string(REPLACE "Brocoli_green_weeds_1" "Broccoli" SALINAS_GT_HEADER "${SALINAS_GT_HEADER}")
  file(WRITE ${WORK}/salinas_gt_renamed.hdr "${SALINAS_GT_HEADER}")
  configure_file(${DATA}/salinas_a/salinas_a_gt.img ${WORK}/salinas_gt_renamed.img COPYONLY)
  cli_test(evaluate-names-unmatched 1 "\"Brocoli_green_weeds_1\" not among the truth classes.*truth classes: \"Broccoli\""
           ${CLI} evaluate --labels ${WORK}/salinas_sid.tif --truth ${WORK}/salinas_gt_renamed.hdr)
  set_tests_properties(cli.evaluate-names-unmatched PROPERTIES FIXTURES_REQUIRED salinas_labels)
  # A truth without class names: refused with both sides, never matched by id on a guess.
  file(READ ${SALINAS_GT} SALINAS_GT_UNNAMED)
  string(REGEX REPLACE "class names = {[^}]*}" "" SALINAS_GT_UNNAMED "${SALINAS_GT_UNNAMED}")
  file(WRITE ${WORK}/salinas_gt_unnamed.hdr "${SALINAS_GT_UNNAMED}")
  configure_file(${DATA}/salinas_a/salinas_a_gt.img ${WORK}/salinas_gt_unnamed.img COPYONLY)
  cli_test(evaluate-truth-without-names 1 "has no class names.*Classifier classes: .*Brocoli_green_weeds_1.*truth classes: \"class 1\".*--truth-names FILE names them"
           ${CLI} evaluate --labels ${WORK}/salinas_sid.tif --truth ${WORK}/salinas_gt_unnamed.hdr)
  set_tests_properties(cli.evaluate-truth-without-names PROPERTIES FIXTURES_REQUIRED salinas_labels)
  # Named by --truth-names, the same truth is matched by name.
  file(WRITE ${WORK}/salinas_names.csv "id,name\n1,Brocoli_green_weeds_1\n2,Corn_senesced_green_weeds\n"
       "3,Lettuce_romaine_4wk\n4,Lettuce_romaine_5wk\n5,Lettuce_romaine_6wk\n6,Lettuce_romaine_7wk\n")
  cli_test(evaluate-truth-names 0 "Brocoli_green_weeds_1 +389( +0){5} +2$" ${CLI} evaluate
           --labels ${WORK}/salinas_sid.tif --truth ${WORK}/salinas_gt_unnamed.hdr
           --truth-names ${WORK}/salinas_names.csv)
  set_tests_properties(cli.evaluate-truth-names PROPERTIES FIXTURES_REQUIRED salinas_labels)
endif()
if(EXISTS ${SALINAS} AND EXISTS ${SALINAS_GT} AND EXISTS ${SAMSON_GT})
  cli_test(evaluate-size-mismatch 1 "salinas_sid.tif: 86 x 83 pixels, but the truth .*samson_gt.hdr is 95 x 95"
           ${CLI} evaluate --labels ${WORK}/salinas_sid.tif --truth ${SAMSON_GT})
  set_tests_properties(cli.evaluate-size-mismatch PROPERTIES FIXTURES_REQUIRED salinas_labels)
endif()
set(ENMAP_LABELS ${DATA}/enmap_potsdam/labels/enmap_potsdam_tile_160_160.tif)
if(EXISTS ${ENMAP_LABELS})
  # The EnMAP labels as shipped (float32 class ids, no names): read, and matched by id with the note.
  cli_test(evaluate-enmap-float-labels 0 "160 labelled pixels evaluated, 0 left unknown"
           ${CLI} evaluate --labels ${ENMAP_LABELS} --truth ${ENMAP_LABELS})
endif()
set(ENMAP_TILE ${DATA}/enmap_potsdam/images/enmap_potsdam_tile_160_160.tif)
if(EXISTS ${ENMAP_TILE} AND EXISTS ${ENMAP_LABELS})
  # The six water-vapour bands hold no data in every pixel: listed by info, left out of the evaluation.
  cli_test(info-enmap-bands-left-out 0 "Bands left out: 6 of 224" ${CLI} info ${ENMAP_TILE})
  cli_test(info-enmap-bands-left-out-json 0 "\"bands_kept\": 218" ${CLI} info --json ${ENMAP_TILE})
  cli_test(evaluate-enmap-tile 0 "overall accuracy 0[.]819"
           ${CLI} evaluate --cube ${ENMAP_TILE} --truth ${ENMAP_LABELS} --measure sam)
  # 1300-1500 nm: 1307, 1319 and 1461-1496 nm besides the six empty bands 1331-1391 nm (no band 1391-1461).
  cli_test(evaluate-enmap-exclude-nm 0 "note: 12 of 224 bands left out [(]6 no data, 6 excluded[)]"
           ${CLI} evaluate --cube ${ENMAP_TILE} --truth ${ENMAP_LABELS} --exclude-nm 1300-1500)
  # A library picked on the tile holds the 218 bands with data (every pixel lacks the six empty ones), and
  # classifies the tile; so do class means from the shipped float labels.
  cli_test(library-pick-enmap 0 "from pixel 5,5 of .*tile_160_160[.]tif"
           ${CLI} library pick --cube ${ENMAP_TILE} --pixel 5,5 --name roof
           --library ${WORK}/enmap_picked.json)
  set_tests_properties(cli.library-pick-enmap PROPERTIES FIXTURES_SETUP enmap_picked)
  cli_test(classify-enmap-picked 0 "roof +[0-9]+ px" ${CLI} classify --cube ${ENMAP_TILE}
           --library ${WORK}/enmap_picked.json --out ${WORK}/enmap_picked.tif)
  set_tests_properties(cli.classify-enmap-picked PROPERTIES FIXTURES_REQUIRED enmap_picked)
  cli_test(library-from-labels-enmap 0 "4 +class 4 +129 pixels" ${CLI} library from-labels --cube ${ENMAP_TILE}
           --labels ${ENMAP_LABELS} --out ${WORK}/enmap_means.json)
  # --bands: the VNIR's bands and the first SWIR ones by number (1-100); the empty bands lie past them.
  cli_test(evaluate-enmap-bands 0 "note: 124 of 224 bands left out [(]6 no data, 118 excluded[)]. compared over the other 100"
           ${CLI} evaluate --cube ${ENMAP_TILE} --truth ${ENMAP_LABELS} --bands 1-100)
  cli_test(evaluate-enmap-bands-past-the-cube 1 "enmap_potsdam_tile_160_160[.]tif: --bands 1-300 names band 300, and the cube has 224 bands"
           ${CLI} evaluate --cube ${ENMAP_TILE} --truth ${ENMAP_LABELS} --bands 1-300)
endif()
if(EXISTS ${SAMSON} AND EXISTS ${SAMSON_GT})
  cli_test(evaluate-samson-endmembers 0 "\"name\": \"Water\"" ${CLI} evaluate --cube ${SAMSON}
           --truth ${SAMSON_GT} --measure sid --references one-pixel --json)
endif()
# The .deb: built with CPack, dependencies real, contents runnable.
add_test(NAME cli.deb-package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR} ${WORK})
# Both install from the build tree: one at a time (a lock; neither needs the other's files).
set_tests_properties(cli.deb-package PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=" RESOURCE_LOCK build_tree_install)

# Camera sources and real-time mapping through the file replay (the test double for a live camera).
cli_test(sources-text 0 "sources.replay +1.0.0 +loaded" ${CLI} sources)
cli_test(sources-json-probe 0 "\"can_open\": true" ${CLI} sources --json --probe ${WORK}/demo)
set_tests_properties(cli.sources-json-probe PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(sources-probe-cannot 0 "cannot open it: .*neither flight.json nor telemetry.csv" ${CLI} sources
         --probe ${WORK})
cli_test(live-replay-json 0 "\"processed\": 2," ${CLI} live --source replay
         --flight ${WORK}/demo --fast --queue 8 --library ${WORK}/demo/library.json --measure sam
         --out ${WORK}/live_map.gpkg --json)
set_tests_properties(cli.live-replay-json PROPERTIES FIXTURES_REQUIRED demo_flight FIXTURES_SETUP live_map)
cli_test(live-by-plugin-id 0 "\"processed\": 2," ${CLI} live --flight ${WORK}/demo --fast
         --library ${WORK}/demo/library.json --classifier classifiers.sid --out ${WORK}/live_map_sid.gpkg --json)
set_tests_properties(cli.live-by-plugin-id PROPERTIES FIXTURES_REQUIRED demo_flight)
# A source's settings are the options its metadata declares: the replay takes none.
cli_test(live-undeclared-source-option 1 "source plugin 'sources.replay': unknown option 'gain' [(]it takes: none[)]"
         ${CLI} live --flight ${WORK}/demo --fast --library ${WORK}/demo/library.json --source-option gain=2
         --out ${WORK}/live_map_gain.gpkg)
set_tests_properties(cli.live-undeclared-source-option PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(live-bad-source-option 2 "--source-option wants KEY=VALUE, not \"gain\"" ${CLI} live --flight ${WORK}/demo
         --source-option gain --out ${WORK}/x.gpkg)
# (The Cuvis plugin as the tests build it, against the fake SDK.)
# A source's declared file settings are inputs of the run: the output may not be one of them (a simulated
# camera takes a dark reference).
cli_test(live-output-is-a-source-file 1 "the output [(]--out[)] is the input .*truth.tif [(]--source-option dark[)]"
         env SPECTRAMAP_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/cuvis/plugins ${CLI} live --source cuvis
         --session ${WORK}/demo/frames/frame_000.img --simulate --library ${WORK}/demo/library.json
         --source-option dark=${WORK}/demo/truth.tif --out ${WORK}/demo/truth.tif)
set_tests_properties(cli.live-output-is-a-source-file PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(sources-list-options 0 "option processing +raw[|]dark[|]reflectance[|]radiance, default raw .* [[]camera, simulated-camera only[]]" env
         SPECTRAMAP_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/cuvis/plugins ${CLI} sources)
# The JSON says what each option is for: factory-dir a live camera's only, settings-dir every target's.
add_test(NAME cli.sources-json-option-targets COMMAND ${CMAKE_COMMAND} -E env
         SPECTRAMAP_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/cuvis/plugins ${Python3_EXECUTABLE}
         ${CMAKE_CURRENT_SOURCE_DIR}/check_source_option_targets.py $<TARGET_FILE:spectramap-cli>)
cli_test(live-replay-json-keys 0 "\"latency_ms_p95\": [0-9.e+-]+," ${CLI} live --flight ${WORK}/demo --fast
         --library ${WORK}/demo/library.json --out ${WORK}/live_map_keys.gpkg --json)
set_tests_properties(cli.live-replay-json-keys PROPERTIES FIXTURES_REQUIRED demo_flight)
# A forced high rate into a one-frame queue: how many are dropped depends on the machine; the report says.
cli_test(live-replay-high-rate 0 "received 30, processed [0-9]+, dropped [0-9]+, failed 0" ${CLI} live
         --flight ${WORK}/demo --rate 5000 --loop --max-frames 30 --queue 1 --out ${WORK}/live_map_fast.gpkg)
set_tests_properties(cli.live-replay-high-rate PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(live-map-evaluates 0 "\"iou\": [0-9.]+" ${CLI} evaluate-map --map ${WORK}/live_map.gpkg
         --truth ${WORK}/demo/truth.tif --json)
set_tests_properties(cli.live-map-evaluates PROPERTIES FIXTURES_REQUIRED live_map)
cli_test(live-no-target 2 "exactly one of --flight, --session or --camera" ${CLI} live --out ${WORK}/x.gpkg)
cli_test(live-bad-rate 2 "--rate wants a positive number" ${CLI} live --flight ${WORK}/demo --rate -3
         --out ${WORK}/x.gpkg)
cli_test(live-missing-flight 1 "no-such-flight: no such file or folder" ${CLI} live --flight ${WORK}/no-such-flight
         --library ${WORK}/demo/library.json --out ${WORK}/x.gpkg)
set_tests_properties(cli.live-missing-flight PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(live-replay-camera 1 "sources.replay' cannot open this: .*cannot open a camera" ${CLI} live --camera
         --library ${WORK}/demo/library.json --out ${WORK}/x.gpkg)
set_tests_properties(cli.live-replay-camera PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(live-single-cube-needs-pose 1 "a single cube carries no pose" ${CLI} live
         --flight ${WORK}/demo/frames/frame_000.img --library ${WORK}/demo/library.json --out ${WORK}/x.gpkg)
set_tests_properties(cli.live-single-cube-needs-pose PROPERTIES FIXTURES_REQUIRED demo_flight)
# The bad-input table (docs/bad-input.md): every row is one of these (broken files from make_bad_inputs.sh).
set(BAD ${WORK}/bad)
add_test(NAME cli.bad-inputs-setup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_bad_inputs.sh ${WORK}/demo ${BAD})
set_tests_properties(cli.bad-inputs-setup PROPERTIES FIXTURES_REQUIRED demo_flight FIXTURES_SETUP bad_inputs)
function(bad_input_test name exit_code regex)
  cli_test(bad-${name} ${exit_code} ${regex} ${ARGN})
  set_tests_properties(cli.bad-${name} PROPERTIES FIXTURES_REQUIRED bad_inputs)
endfunction()
bad_input_test(truncated-cube 1 "truncated.img: the data file holds 19 bytes .* = 24 bytes [(]truncated[?][)]"
               ${CLI} info ${BAD}/truncated.hdr)
bad_input_test(header-smaller-than-data 1 "oversized.img: the data file holds 100 bytes but the header .* = 24 bytes"
               ${CLI} info ${BAD}/oversized.hdr)
bad_input_test(unknown-data-type 1
               "datatype.hdr: header field \"data type\" is \"77\". allowed: 1, 2, 3, 4, 5, 6, 9, 12, 13, 14, 15"
               ${CLI} info ${BAD}/datatype.hdr)
bad_input_test(zero-bands 1 "zerobands.hdr: header field \"bands\" is \"0\". allowed: a whole number from 1 to 2147483647"
               ${CLI} info ${BAD}/zerobands.hdr)
bad_input_test(not-a-raster 1 "garbage.img: not a raster format Spectramap reads" ${CLI} info ${BAD}/garbage.img)
# ENVI header values outside the format: refused before GDAL reads the header.
bad_input_test(header-interleave 1 "interleave.hdr: header field \"interleave\" is \"xyz\". allowed: bsq, bil or bip"
               ${CLI} info ${BAD}/interleave.hdr)
bad_input_test(header-data-type-7 1
               "datatype7.hdr: header field \"data type\" is \"7\". allowed: .* [(]the ENVI types. Spectramap reads 1, 2, 3, 4, 5, 12, 13, 14, 15[)]"
               ${CLI} info ${BAD}/datatype7.img)
bad_input_test(header-byte-order 1 "byteorder.hdr: header field \"byte order\" is \"3\". allowed: 0 [(]little-endian[)] or 1"
               ${CLI} info ${BAD}/byteorder.hdr)
bad_input_test(header-offset-negative 1 "offset.hdr: header field \"header offset\" is \"-4\". allowed: a whole number of bytes"
               ${CLI} info ${BAD}/offset.hdr)
bad_input_test(header-samples-over-32-bits 1
               "samples64.hdr: header field \"samples\" is \"4294967297\". allowed: a whole number from 1 to 2147483647"
               ${CLI} info ${BAD}/samples64.hdr)
# Special files: refused by what they are, before anything opens (and blocks on) them.
bad_input_test(fifo-data-file 1 "fifodata.img: is a FIFO [(]named pipe[)], not a regular file" ${CLI} info ${BAD}/fifodata.hdr)
bad_input_test(fifo-header 1 "fifoheader.hdr: is a FIFO [(]named pipe[)], not a regular file" ${CLI} info ${BAD}/fifoheader.img)
bad_input_test(fifo-library 1 "fifo.json: is a FIFO [(]named pipe[)], not a regular file" ${CLI} classify
               --cube ${BAD}/one.hdr --library ${BAD}/fifo.json --out ${BAD}/x.tif)
bad_input_test(header-is-a-folder 1 "folderheader.hdr: is a folder, not a regular file" ${CLI} info ${BAD}/folderheader.img)
set_tests_properties(cli.bad-fifo-data-file cli.bad-fifo-header cli.bad-fifo-library PROPERTIES TIMEOUT 30)
# Files that would open other files: a VRT, a GDAL virtual file system path.
bad_input_test(vrt-over-passwd 1 "passwd.vrt: is a GDAL virtual raster [(]VRT[)], which is not accepted" ${CLI} classify
               --cube ${BAD}/passwd.vrt --library ${BAD}/good.json --out ${BAD}/x.tif)
bad_input_test(vrt-over-a-cube 1 "wrap.vrt: is a GDAL virtual raster [(]VRT[)], which is not accepted" ${CLI} info
               ${BAD}/wrap.vrt)
bad_input_test(vsicurl-path 1 "/vsicurl/http://127.0.0.1:9/x.tif: GDAL virtual file system paths [(]/vsi...[)] are not accepted"
               ${CLI} info /vsicurl/http://127.0.0.1:9/x.tif)
set_tests_properties(cli.bad-vsicurl-path PROPERTIES TIMEOUT 10)
# A VRT on purpose: --allow-vrt (or SPECTRAMAP_ALLOW_VRT=1) reads one whose sources are local cubes; sources
# that are other files or /vsi paths stay refused.
bad_input_test(vrt-allowed 0 "\"width\": 1" ${CLI} info --json --allow-vrt ${BAD}/wrap.vrt)
bad_input_test(vrt-allowed-by-environment 0 "\"width\": 1" ${CLI} info --json ${BAD}/wrap.vrt)
set_tests_properties(cli.bad-vrt-allowed-by-environment PROPERTIES ENVIRONMENT "SPECTRAMAP_ALLOW_VRT=1")
bad_input_test(vrt-allowed-over-passwd 1
               "passwd.vrt: a source of this VRT is refused: /etc/passwd: not a raster format Spectramap reads"
               ${CLI} classify --allow-vrt --cube ${BAD}/passwd.vrt --library ${BAD}/good.json --out ${BAD}/x.tif)
bad_input_test(vrt-allowed-vsi-source 1
               "vsisource.vrt: a source of this VRT is refused: /vsicurl/http://127.0.0.1:9/x.tif: GDAL virtual file system paths"
               ${CLI} info --allow-vrt ${BAD}/vsisource.vrt)
set_tests_properties(cli.bad-vrt-allowed-vsi-source PROPERTIES TIMEOUT 10)
# A map is read only from a regular GeoPackage file: no OGR VRT, FIFO or folder.
bad_input_test(map-is-an-ogr-vrt 1 "map.vrt: is an OGR virtual vector file [(]VRT[)], which is not accepted" ${CLI}
               evaluate-map --map ${BAD}/map.vrt --truth ${WORK}/demo/truth.tif)
bad_input_test(map-is-a-fifo 1 "fifomap.gpkg: is a FIFO [(]named pipe[)], not a regular file" ${CLI}
               evaluate-map --map ${BAD}/fifomap.gpkg --truth ${WORK}/demo/truth.tif)
set_tests_properties(cli.bad-map-is-a-fifo PROPERTIES TIMEOUT 30)
bad_input_test(map-is-a-folder 1 "foldermap.gpkg: is a folder, not a regular file" ${CLI}
               evaluate-map --map ${BAD}/foldermap.gpkg --truth ${WORK}/demo/truth.tif)
# A file name that is not UTF-8 is used as its bytes (QCoreApplication's decoded arguments would lose them).
add_test(NAME cli.bad-name-not-utf8 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/name_not_utf8_test.sh ${CLI} ${BAD})
set_tests_properties(cli.bad-name-not-utf8 PROPERTIES FIXTURES_REQUIRED bad_inputs)
bad_input_test(one-pixel-cube 0 "grass +1 px +100.0 %" ${CLI} classify --cube ${BAD}/one.hdr
               --library ${BAD}/good.json --out ${BAD}/one_labels.tif)
# Label rasters stored as floats: whole numbers are read; anything else names the file, the pixel and its value.
bad_input_test(float-label-half 1 "halflabel[.]img: pixel [(]1, 0[)] holds 1[.]5, not a whole number"
               ${CLI} evaluate --cube ${BAD}/one.hdr --truth ${BAD}/halflabel.hdr)
bad_input_test(float-label-negative 1 "neglabel[.]img: pixel [(]1, 0[)] holds -1, outside the label range 0-65535"
               ${CLI} evaluate --cube ${BAD}/one.hdr --truth ${BAD}/neglabel.hdr)
bad_input_test(float-label-too-large 1 "biglabel[.]img: pixel [(]1, 0[)] holds 70000, outside the label range"
               ${CLI} evaluate --cube ${BAD}/one.hdr --truth ${BAD}/biglabel.hdr)
bad_input_test(float-label-whole 0 "classes matched by id: the truth has no class names. --truth-names FILE names them"
               ${CLI} evaluate --cube ${BAD}/one.hdr --truth ${BAD}/floatlabel.hdr)
bad_input_test(truth-names-named 0 "\"name\": \"grass\"" ${CLI} evaluate --cube ${BAD}/one.hdr
               --truth ${BAD}/floatlabel.hdr --truth-names ${BAD}/names.csv --json)
bad_input_test(truth-names-bad-line 1 "badnames[.]csv: line 3 [(]\"grass.2\"[)]: wants id,name"
               ${CLI} evaluate --cube ${BAD}/one.hdr --truth ${BAD}/floatlabel.hdr --truth-names ${BAD}/badnames.csv)
# Band masks: bands the bbl marks bad or without data in any pixel are left out; none left is an error.
bad_input_test(all-bands-bad 1 "allbad[.]img: every band is bad [(]bbl[)] or holds no data in every pixel"
               ${CLI} classify --cube ${BAD}/allbad.hdr --library ${BAD}/good.json --out ${BAD}/x.tif)
bad_input_test(all-bands-no-data 1 "allnodata[.]img: every band is bad [(]bbl[)] or holds no data in every pixel"
               ${CLI} evaluate --cube ${BAD}/allnodata.hdr --truth ${BAD}/floatlabel.hdr)
bad_input_test(bbl-length 1 "bblcount[.]img: the bad band list [(]bbl[)] has 3 entries for 4 bands"
               ${CLI} info ${BAD}/bblcount.hdr)
bad_input_test(exclude-nm-every-band 1 "one[.]img: --exclude-nm 400-800 leaves no band of 4 to classify with"
               ${CLI} classify --cube ${BAD}/one.hdr --library ${BAD}/good.json --out ${BAD}/x.tif --exclude-nm 400-800)
bad_input_test(bands-not-a-range 2 "--bands: \"0-3\" is no band number or range FIRST-LAST [(]bands count from 1"
               ${CLI} classify --cube ${BAD}/one.hdr --library ${BAD}/good.json --out ${BAD}/x.tif --bands 0-3)
bad_input_test(bands-every-band-out 1 "one[.]img: --exclude-nm 400-600 with --bands 1-2 leaves no band of 4 to classify with"
               ${CLI} classify --cube ${BAD}/one.hdr --library ${BAD}/good.json --out ${BAD}/x.tif --exclude-nm 400-600 --bands 1-2)
bad_input_test(exclude-nm-not-a-range 2 "--exclude-nm: \"1340\" is no wavelength range FROM-TO in nm"
               ${CLI} classify --cube ${BAD}/one.hdr --library ${BAD}/good.json --out ${BAD}/x.tif --exclude-nm 1340)
bad_input_test(info-bbl-band 0 "band 3 [(]650[.]0 nm[)] +bbl"
               ${CLI} info ${BAD}/onebadband.hdr)
bad_input_test(classify-bbl-band 0 "note: 1 of 4 bands left out [(]1 bbl[)]"
               ${CLI} classify --cube ${BAD}/onebadband.hdr --library ${BAD}/good.json --out ${BAD}/onebad_labels.tif)
bad_input_test(unknown-wavelength-unit 1 "units.img: unknown wavelength unit \"furlongs\"" ${CLI} info ${BAD}/units.hdr)
bad_input_test(ambiguous-wavelengths 1 "have no unit and look neither like nm nor like micrometres"
               ${CLI} info ${BAD}/ambiguousunits.hdr)
bad_input_test(wavelength-count 1 "wlcount.img: the header lists 3 wavelengths for 4 bands" ${CLI} info ${BAD}/wlcount.hdr)
bad_input_test(band-names-count 1 "bandnames.img: the header lists 3 band names for 4 bands" ${CLI} info ${BAD}/bandnames.hdr)
bad_input_test(nan-inf-samples 0 "unknown +3 px +75.0 %" ${CLI} classify --cube ${BAD}/nan.hdr
               --library ${BAD}/good.json --out ${BAD}/nan_labels.tif)
bad_input_test(library-no-overlap 1 "nooverlap.json: class \"swir\": 4 of the cube's bands .* lie outside its spectrum's range"
               ${CLI} classify --cube ${BAD}/nan.hdr --library ${BAD}/nooverlap.json --out ${BAD}/x.tif)
bad_input_test(library-value-count 1 "countmismatch.json: classes.0. .\"grass\".\\.spectra.0.: 3 values but 4 wavelengths"
               ${CLI} classify --cube ${BAD}/nan.hdr --library ${BAD}/countmismatch.json --out ${BAD}/x.tif)
bad_input_test(library-huge-value 1 "huge.json: class \"grass\": its reference value .* is too large to classify with"
               ${CLI} classify --cube ${BAD}/nan.hdr --library ${BAD}/huge.json --out ${BAD}/x.tif)
bad_input_test(library-empty 1 "empty.json: the library has no classes" ${CLI} classify --cube ${BAD}/nan.hdr
               --library ${BAD}/empty.json --out ${BAD}/x.tif)
bad_input_test(library-duplicate-names 1 "duplicate.json: classes.1. .\"grass\".: duplicate class name" ${CLI} classify
               --cube ${BAD}/nan.hdr --library ${BAD}/duplicate.json --out ${BAD}/x.tif)
bad_input_test(library-nan-value 1 "nanvalue.json: not valid JSON: illegal number at line 1, column [0-9]+" ${CLI}
               classify --cube ${BAD}/nan.hdr --library ${BAD}/nanvalue.json --out ${BAD}/x.tif)
bad_input_test(library-truncated 1 "truncated.json: not valid JSON: unterminated object" ${CLI} classify
               --cube ${BAD}/nan.hdr --library ${BAD}/truncated.json --out ${BAD}/x.tif)
bad_input_test(library-newer 1 "newer.json: written by a newer Spectramap: schema version 7" ${CLI} library list
               ${BAD}/newer.json)
bad_input_test(csv-ragged-row 1 "ragged.csv: line 3: has 2 values, but the header has 3 wavelengths" ${CLI} library
               import ${BAD}/ragged.csv --out ${BAD}/x.json)
bad_input_test(ecostress-truncated 1 "has 2 data rows, but its header says \"Number of X Values: 4\"" ${CLI} library
               import ${BAD}/truncated.spectrum.txt --out ${BAD}/x.json)
bad_input_test(flight-missing-gps 1 "bad_no_gps.json: frame 0: \"latitudeDeg\" is missing" ${CLI} process
               --flight ${WORK}/demo/bad_no_gps.json --out ${BAD}/x.gpkg)
bad_input_test(flight-latitude-range 1 "frame 1: latitudeDeg 95 is outside \\[-90, 90\\]" ${CLI} process
               --flight ${WORK}/demo/bad_lat_range.json --out ${BAD}/x.gpkg)
bad_input_test(flight-longitude-range 1 "frame 0: longitudeDeg -200 is outside \\[-180, 180\\]" ${CLI} process
               --flight ${WORK}/demo/bad_lon_range.json --out ${BAD}/x.gpkg)
bad_input_test(flight-negative-height 1 "frame 0: heightAglM must be > 0 .*, not -40" ${CLI} process
               --flight ${WORK}/demo/bad_height.json --out ${BAD}/x.gpkg)
bad_input_test(flight-fov-0 1 "camera: fovDeg 0 is outside 0..180 degrees" ${CLI} process
               --flight ${WORK}/demo/bad_fov0.json --out ${BAD}/x.gpkg)
bad_input_test(flight-fov-180 1 "frame 0: fovDeg 180 is outside 0..180 degrees" ${CLI} process
               --flight ${WORK}/demo/bad_fov180.json --out ${BAD}/x.gpkg)
bad_input_test(flight-time-order 1 "frame 0: taken at .* before frame 1 .*: frames must be in time order" ${CLI} process
               --flight ${WORK}/demo/bad_time_order.json --out ${BAD}/x.gpkg)
bad_input_test(flight-missing-cube 1 "frame 1: cube file frames/missing.img does not exist" ${CLI} process
               --flight ${WORK}/demo/bad_no_cube.json --out ${BAD}/x.gpkg)
bad_input_test(flight-time-without-zone 1 "frame 0: timeUtc \"2024-04-18T16:30:00\" is not an ISO-8601 time with a zone"
               ${CLI} process --flight ${WORK}/demo/bad_no_zone.json --out ${BAD}/x.gpkg)
bad_input_test(flight-newer 1 "format version 9 was written by a newer Spectramap" ${CLI} process
               --flight ${WORK}/demo/bad_newer.json --out ${BAD}/x.gpkg)
# Absurd heights and fields of view: an error naming the frame, in bounded memory (1.5 GB of address space, two
# threads so that the limit does not depend on the machine's cores; the map's grid index once grew past 5.8 GB).
# A sanitizer build reserves terabytes of shadow address space, so there ASan's own limit on resident memory
# (hard_rss_limit_mb: the run ends with a report beyond it) bounds the same runs instead.
if(SPECTRAMAP_SANITIZE STREQUAL "")
  set(IN_BOUNDED_MEMORY sh -c "ulimit -v 1500000 && exec \"$0\" \"$@\"")
else()
  set(IN_BOUNDED_MEMORY sh -c "ASAN_OPTIONS=\"$ASAN_OPTIONS:hard_rss_limit_mb=1500\" exec \"$0\" \"$@\"")
endif()
bad_input_test(flight-height-1e9 1 "frame 0 [(][^()]*frame_000[.]img[)]: its ground footprint is [0-9.e+]+ km across, more than the 20 km a frame may cover"
               ${IN_BOUNDED_MEMORY} ${CLI} process
               --flight ${WORK}/demo/bad_height_1e9.json --out ${BAD}/x.gpkg --threads 2)
bad_input_test(flight-fov-179.9 1 "frame 0 [(][^()]*frame_000[.]img[)]: its ground footprint is [0-9.e+]+ km across, more than the 20 km a frame may cover"
               ${IN_BOUNDED_MEMORY} ${CLI} process
               --flight ${WORK}/demo/bad_fov_179_9.json --out ${BAD}/x.gpkg --threads 2)
set_tests_properties(cli.bad-flight-height-1e9 cli.bad-flight-fov-179.9 PROPERTIES TIMEOUT 60)
# A grid whose size follows from numbers given: the class mosaic of a 1 mm cell (1e-3 m over a 40 m flight).
bad_input_test(mosaic-cell-too-small 1 "mosaic of 1e-05 m cells [(]a larger cell[?][)]: [0-9]+ x [0-9]+ cells, more than the 1074 million a grid may have"
               ${IN_BOUNDED_MEMORY} ${CLI} process --flight ${WORK}/demo --out ${BAD}/x.gpkg
               --mosaic ${BAD}/x.tif --mosaic-cell-m 0.00001 --threads 2)
# A flight across the antimeridian maps in the first frame's zone; GeoJSON and KML split it at 180 degrees.
add_test(NAME cli.bad-flight-antimeridian COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/antimeridian_test.sh ${CLI}
         ${WORK}/demo/bad_antimeridian.json ${BAD})
set_tests_properties(cli.bad-flight-antimeridian PROPERTIES FIXTURES_REQUIRED bad_inputs)
bad_input_test(flight-band-count 1 "frame 0 [(][^()]*frame_000[.]img[)]: the cube has 40 bands, but the flight's camera has 41"
               ${CLI} process --flight ${WORK}/demo/bad_bands.json --out ${BAD}/x.gpkg)
# Telemetry tables: each row exactly the header's cells, each column once, whole numbers in range.
bad_input_test(telemetry-decimal-comma 1 "tele_comma/telemetry.csv: line 2: has 9 cells but the header has 8" ${CLI} live
               --flight ${WORK}/demo/tele_comma --library ${WORK}/demo/library.json --out ${BAD}/x.gpkg)
bad_input_test(telemetry-duplicate-column 1
               "telemetry.csv: line 1: the header names column 'latitude_deg' twice [(]columns 3 and 9[)]" ${CLI} live
               --flight ${WORK}/demo/tele_duplicate --library ${WORK}/demo/library.json --out ${BAD}/x.gpkg)
bad_input_test(telemetry-nan-id 1 "telemetry.csv: line 2: 'id' is not a whole number: \"NaN\"" ${CLI} live
               --flight ${WORK}/demo/tele_nan_id --library ${WORK}/demo/library.json --out ${BAD}/x.gpkg)
bad_input_test(telemetry-latitude 1 "telemetry.csv: line 2: 'latitude_deg' 95 is outside \\[-90, 90\\]" ${CLI} live
               --flight ${WORK}/demo/tele_latitude --library ${WORK}/demo/library.json --out ${BAD}/x.gpkg)
bad_input_test(output-folder-missing 1 "no-such-folder/labels.tif: the output folder does not exist" ${CLI} classify
               --cube ${BAD}/nan.hdr --library ${BAD}/good.json --out ${BAD}/no-such-folder/labels.tif)
bad_input_test(output-folder-is-a-file 1 "good.json/labels.tif: the output folder .*good.json is not a folder" ${CLI}
               classify --cube ${BAD}/nan.hdr --library ${BAD}/good.json --out ${BAD}/good.json/labels.tif)
# /proc takes no new files, even from root (for whom permission bits do not apply).
bad_input_test(output-folder-not-writable 1 "/proc/labels.tif: cannot write in the output folder /proc: " ${CLI} classify
               --cube ${BAD}/nan.hdr --library ${BAD}/good.json --out /proc/labels.tif)
add_test(NAME cli.bad-disk-full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh ${CLI} ${WORK}
         ${WORK}/demo/frames/frame_000.img ${WORK}/demo/library.json)
set_tests_properties(cli.bad-disk-full PROPERTIES FIXTURES_REQUIRED demo_flight)
# Nothing lost, nothing read that should not be: every output format on a full disk, killed mid-write,
# interrupted; one run's outputs all or nothing; outputs that are inputs; names without an extension.
foreach(case disk-full all-or-nothing no-extension input-output kill process-signals live-signals)
  add_test(NAME cli.bad-output-${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.sh ${CLI} ${WORK}
           ${WORK}/demo ${case})
  set_tests_properties(cli.bad-output-${case} PROPERTIES FIXTURES_REQUIRED demo_flight TIMEOUT 600)
endforeach()
bad_input_test(output-is-the-flight-file 1 "flight.json: the output [(]--out[)] is the input .*flight.json [(]the flight file[)]"
               ${CLI} process --flight ${BAD}/flight --out ${BAD}/flight/flight.json)
bad_input_test(output-is-the-library 1 "good.json: the output [(]--out[)] is the input .*good.json [(]--library[)]"
               ${CLI} classify --cube ${BAD}/nan.hdr --library ${BAD}/good.json --out ${BAD}/good.json)
bad_input_test(output-is-the-cube-header 1 "nan.hdr: the output [(]--out[)] is the input .*nan.hdr [(]--cube[)]"
               ${CLI} classify --cube ${BAD}/nan.hdr --library ${BAD}/good.json --out ${BAD}/nan.hdr)
# A row of docs/bad-input.md that needs none of its files: only the throwing plugin's folder on the path.
cli_test(bad-plugin-constructor-throws 0 "why: its constructor threw: test plugin: no licence found" ${CLI} plugins)
set_tests_properties(cli.bad-plugin-constructor-throws PROPERTIES
                     ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=$<TARGET_FILE_DIR:spectramap_test_throwingctor_plugin>")
# A live frame that fails is named (frame id, file, reason), not only counted.
add_test(NAME cli.bad-live-frame-named COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_failed_frame_test.sh ${CLI} ${WORK})

# Calibration (issue 19): a panel in a frame (one: a white reference), written into the flight, which the
# pipeline then applies; reflectance cubes; the refusals.
set_tests_properties(cli.demo-data-textured PROPERTIES FIXTURES_SETUP demo_textured)
cli_test(calibrate-one-panel 0 "calibration: white-reference from panel .panel 1. \\(frame 0\\)"
         ${CLI} calibrate --flight ${WORK}/demo --panel 0:2,2,6,6=0.5 --out ${WORK}/demo/flight_calibrated.json)
set_tests_properties(cli.calibrate-one-panel PROPERTIES FIXTURES_REQUIRED demo_flight FIXTURES_SETUP demo_calibrated)
cli_test(process-calibrated 0 "cube values: raw counts, calibrated to reflectance \\(white-reference: panel"
         ${CLI} process --flight ${WORK}/demo/flight_calibrated.json --library ${WORK}/demo/library.json
         --out ${WORK}/demo_map_calibrated.gpkg)
set_tests_properties(cli.process-calibrated PROPERTIES FIXTURES_REQUIRED demo_calibrated)
cli_test(process-uncalibrated-says-so 0 "cube values: as stored" ${CLI} process --flight ${WORK}/demo
         --library ${WORK}/demo/library.json --out ${WORK}/demo_map_as_stored.gpkg)
set_tests_properties(cli.process-uncalibrated-says-so PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(calibrate-json 0 "\"saturated_pixels\": 0"
         ${CLI} calibrate --flight ${WORK}/demo --panel 0:2,2,6,6=0.5 --out ${WORK}/calibrated_json.json --json)
set_tests_properties(cli.calibrate-json PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(calibrate-write-cubes 0 "wrote .*calibrated_cubes.json" ${CLI} calibrate --flight ${WORK}/demo
         --panel 0:2,2,6,6=0.5 --out ${WORK}/calibrated_cubes.json --write-cubes ${WORK}/reflectance_cubes)
set_tests_properties(cli.calibrate-write-cubes PROPERTIES FIXTURES_REQUIRED demo_flight FIXTURES_SETUP demo_reflectance)
cli_test(process-reflectance-cubes 0 "cube values: reflectance \\(spectramap-cli calibrate" ${CLI} process
         --flight ${WORK}/calibrated_cubes.json --library ${WORK}/demo/library.json --out ${WORK}/demo_map_refl.gpkg)
set_tests_properties(cli.process-reflectance-cubes PROPERTIES FIXTURES_REQUIRED demo_reflectance)
cli_test(calibrate-reflectance-twice 1 "the cubes are reflectance already \\(spectramap-cli calibrate" ${CLI}
         calibrate --flight ${WORK}/calibrated_cubes.json --panel 0:2,2,6,6=0.5 --out ${WORK}/twice.json)
set_tests_properties(cli.calibrate-reflectance-twice PROPERTIES FIXTURES_REQUIRED demo_reflectance)
cli_test(info-reflectance-cube 0 "\"sample_type\": \"int16\"" ${CLI} info --json ${WORK}/reflectance_cubes/frame_000_reflectance.img)
set_tests_properties(cli.info-reflectance-cube PROPERTIES FIXTURES_REQUIRED demo_reflectance)
cli_test(calibrate-panel-outside 1 "panel .panel 1. \\(frame 0\\): the panel rectangle 40,40 20 x 20 px is not inside the 48 x 48 px frame"
         ${CLI} calibrate --flight ${WORK}/demo --panel 0:40,40,20,20=0.9 --out ${WORK}/outside.json)
set_tests_properties(cli.calibrate-panel-outside PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(calibrate-panel-no-frame 1 "the flight has no frame 7" ${CLI} calibrate --flight ${WORK}/demo
         --panel 7:2,2,6,6=0.5 --out ${WORK}/noframe.json)
set_tests_properties(cli.calibrate-panel-no-frame PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(calibrate-dark-other-bands 1 "frame_000.img: the dark cube has 20 bands, the flight's camera 40"
         ${CLI} calibrate --flight ${WORK}/demo --panel 0:2,2,6,6=0.5 --dark ${WORK}/demo-textured/frames/frame_000.img
         --out ${WORK}/dark.json)
set_tests_properties(cli.calibrate-dark-other-bands PROPERTIES FIXTURES_REQUIRED "demo_flight;demo_textured")
cli_test(calibrate-out-is-input 1 "refusing to overwrite it" ${CLI} calibrate --flight ${WORK}/demo
         --panel 0:2,2,6,6=0.5 --out ${WORK}/demo/flight.json)
set_tests_properties(cli.calibrate-out-is-input PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(calibrate-bad-panel 2 "--panel \"0:2,2,0,6=0.5\" is not FRAME:X,Y,W,H=REFL" ${CLI} calibrate --flight x
         --out y --panel 0:2,2,0,6=0.5)
cli_test(calibrate-percent-panel 2 "REFL a fraction in \\(0, 1.5\\]" ${CLI} calibrate --flight x --out y --panel 0:2,2,6,6=95)
cli_test(calibrate-nothing 2 "give a white-reference cube \\(--white-cube\\) or panels" ${CLI} calibrate --flight x --out y)
cli_test(calibrate-missing-panels-file 1 "no-panels.json: the panels file does not exist" ${CLI} calibrate
         --flight x --out y --panels ${WORK}/no-panels.json)
cli_test(library-pick-window 0 "(created class|added a spectrum to class) \"mean\" .* from pixel 10,10" ${CLI} library pick --cube ${WORK}/demo/frames/frame_000.img
         --pixel 10,10 --window 3 --name mean --library ${WORK}/picked_window.json)
set_tests_properties(cli.library-pick-window PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(library-pick-even-window 2 "--window wants an odd number of pixels" ${CLI} library pick --cube x.img --pixel 1,1
         --window 2 --name m --library ${WORK}/picked_even.json)

# Flight logs: log info on each format (the DataFlash and CSV seeds of the fuzz corpora), and bad inputs.
set(LOG_SEEDS ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus)
cli_test(log-info-dataflash 0 "Format: +ArduPilot DataFlash" ${CLI} log info ${LOG_SEEDS}/dataflash/arducopter.bin)
cli_test(log-info-dataflash-utc 0 "Time span: +2024-02-05T10:17:18.789Z" ${CLI} log info
         ${LOG_SEEDS}/dataflash/arducopter.bin)
cli_test(log-info-written-ulog-json 0 "\"attitudes\": 8" ${CLI} log info --json ${LOG_SEEDS}/ulog/written.ulg)
cli_test(log-info-dji 0 "Format: +DJI flight record CSV" ${CLI} log info ${LOG_SEEDS}/csv_flight_log/dji.csv)
cli_test(log-info-dji-no-fix 0 "Warning: +1 row[(]s[)] without a position fix" ${CLI} log info
         ${LOG_SEEDS}/csv_flight_log/dji.csv)
cli_test(log-info-mapped-csv 0 "Headings: +2" ${CLI} log info ${LOG_SEEDS}/csv_flight_log/mapped.csv
         --log-columns time=t,lat=Lat,lon=Lon,alt=Alt,yaw=Yaw)
cli_test(log-info-csv-no-mapping 1 "mapped.csv: is not a ULog, a DataFlash log or a DJI flight record CSV" ${CLI}
         log info ${LOG_SEEDS}/csv_flight_log/mapped.csv)
cli_test(log-info-bad-role 2 "--log-columns: .*unknown role \"speed\"" ${CLI} log info
         ${LOG_SEEDS}/csv_flight_log/mapped.csv --log-columns time=t,speed=Lat)
cli_test(log-info-missing 1 "/nonexistent/log.ulg: no such file" ${CLI} log info /nonexistent/log.ulg)
cli_test(log-no-action 2 "log wants an action: info" ${CLI} log)
file(WRITE ${WORK}/log-bad-number.csv "t,Lat,Lon\n1713457800,52.1,13.2\n1713457801,52.x,13.3\n")
cli_test(log-info-bad-number 1 "log-bad-number.csv: line 3, column 'Lat': \"52.x\" is not a number" ${CLI} log info
         ${WORK}/log-bad-number.csv --log-columns time=t,lat=Lat,lon=Lon)
file(WRITE ${WORK}/log-unknown.txt "just some text\n")
cli_test(log-info-unknown-format 1 "log-unknown.txt: is not a ULog, a DataFlash log or a DJI flight record CSV"
         ${CLI} log info ${WORK}/log-unknown.txt)
cli_test(log-info-truncated-seed 1 "tagged_prefix.ulg: truncated at byte 6000" ${CLI} log info
         ${LOG_SEEDS}/ulog/tagged_prefix.ulg)
set(PX4_EVENTS ${DATA}/px4_ulog/sample_px4_events.ulg)
if(EXISTS ${PX4_EVENTS})
  cli_test(log-info-px4 0 "Positions: +423" ${CLI} log info ${PX4_EVENTS})
  cli_test(log-info-px4-span 0 "Time span: +2024-03-18T14:49:19.526Z - 2024-03-18T14:49:41.470Z" ${CLI} log info
           ${PX4_EVENTS})
  cli_test(log-info-px4-no-fix 0 "\"160 vehicle_gps_position row[(]s[)] without a 3D fix were dropped\"" ${CLI}
           log info --json ${PX4_EVENTS})
  # A log cut mid-message, as `head -c` makes it (or a power loss): cut in its data, what came before is read
  # with a warning; cut before its first GPS fix with UTC, nothing can be put on UTC.
  add_test(NAME cli.log-truncate-px4 COMMAND sh -c "head -c 800000 \"$0\" > \"$1\" && head -c 100000 \"$0\" > \"$2\""
           ${PX4_EVENTS} ${WORK}/truncated.ulg ${WORK}/truncated-early.ulg)
  set_tests_properties(cli.log-truncate-px4 PROPERTIES FIXTURES_SETUP truncated_ulog)
  cli_test(log-info-truncated 0 "Warning: +cut short at byte 800000: a 'D' message of [0-9]+ bytes at byte [0-9]+ runs past the end and was dropped"
           ${CLI} log info ${WORK}/truncated.ulg)
  cli_test(log-info-truncated-early 1 "truncated-early.ulg: has no GPS fix with a UTC time"
           ${CLI} log info ${WORK}/truncated-early.ulg)
  set_tests_properties(cli.log-info-truncated cli.log-info-truncated-early PROPERTIES FIXTURES_REQUIRED truncated_ulog)
endif()

# flight import: the demo's cubes with a camera record (camera time only, 2.5 s behind GPS) and a CSV flight
# log of a drone that takes off at 16:29:50 and hovers over the frames at 40 m until 16:30:20.
set(IMPORT ${WORK}/import)
set(import_log "t,lat,lon,alt,yaw\n1713457790,30.6299,-96.48,90,1.28\n")
set(import_far_log "t,lat,lon,alt,yaw\n")
foreach(second RANGE 1713457791 1713457820)
  string(APPEND import_log "${second},30.6299,-96.48,130,1.28\n${second}.5,30.6299,-96.48,130,1.28\n")
  math(EXPR far "${second} + 1000")
  string(APPEND import_far_log "${far},30.6299,-96.48,130,1.28\n")
endforeach()
file(WRITE ${IMPORT}/log.csv "${import_log}")
file(WRITE ${IMPORT}/far.csv "${import_far_log}")
set(import_cubes ${WORK}/demo/frames)
file(WRITE ${IMPORT}/ok/telemetry.csv "cube,time_utc\n${import_cubes}/frame_000.img,2024-04-18T16:29:57.500Z\n${import_cubes}/frame_001.img,2024-04-18T16:30:01.031Z\n")
file(WRITE ${IMPORT}/late/telemetry.csv "cube,time_utc\n${import_cubes}/frame_000.img,2024-04-18T16:29:57.500Z\n${import_cubes}/frame_001.img,2024-04-18T16:31:41.031Z\n")
file(WRITE ${IMPORT}/no_time/telemetry.csv "cube,time_utc\n${import_cubes}/frame_000.img,\n")
set(import_args --log-columns time=t,lat=lat,lon=lon,alt=alt,yaw=yaw --camera-fov-deg 35)
cli_test(flight-import-ok 0 "Frames: +2 frames kept, none left out" ${CLI} flight import --frames ${IMPORT}/ok
         --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5 --out ${IMPORT}/ok/flight.json)
cli_test(flight-import-ok-offset 0 "Clock: +time offset 2.500 s [(]given[)]" ${CLI} flight import
         --frames ${IMPORT}/ok --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5 --out ${IMPORT}/ok/f2.json)
cli_test(flight-import-ok-track 0 "Track: +2024-04-18T16:29:50.000Z - 2024-04-18T16:30:20.500Z [(]30.5 s[)], 0.0 m long"
         ${CLI} flight import --frames ${IMPORT}/ok --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5
         --out ${IMPORT}/ok/f3.json)
cli_test(flight-import-left-out 0 "Frames: +1 frame kept, 1 left out:" ${CLI} flight import
         --frames ${IMPORT}/late --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5)
cli_test(flight-import-left-out-by-id 0 "  frame 1: after the log" ${CLI} flight import
         --frames ${IMPORT}/late --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5)
cli_test(flight-import-strict 1 "log.csv: 1 of 2 frames are not covered by the flight log [(]--strict[)]" ${CLI}
         flight import --frames ${IMPORT}/late --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5 --strict)
cli_test(flight-import-log-not-covering 1 "far.csv: the flight log covers none of the 2 frames" ${CLI}
         flight import --frames ${IMPORT}/ok --log ${IMPORT}/far.csv ${import_args} --time-offset-s 2.5)
cli_test(flight-import-no-time 1 "telemetry.csv: line 2: frame 0 has no 'time_utc'" ${CLI} flight import
         --frames ${IMPORT}/no_time --log ${IMPORT}/log.csv ${import_args} --time-offset-s 2.5)
cli_test(flight-import-no-camera-gps 1 "has no GPS fixes .* give --time-offset-s" ${CLI} flight import
         --frames ${IMPORT}/ok --log ${IMPORT}/log.csv ${import_args})
set_tests_properties(cli.flight-import-ok cli.flight-import-ok-offset cli.flight-import-ok-track
                     cli.flight-import-left-out cli.flight-import-left-out-by-id cli.flight-import-strict
                     cli.flight-import-log-not-covering cli.flight-import-no-time cli.flight-import-no-camera-gps
                     PROPERTIES FIXTURES_REQUIRED demo_flight)
cli_test(flight-import-no-log 2 "missing required option --log" ${CLI} flight import --frames ${IMPORT}/ok)
cli_test(flight-import-bad-boresight 2 "--boresight wants three numbers in degrees: yaw,pitch,roll" ${CLI}
         flight import --frames ${IMPORT}/ok --log ${IMPORT}/log.csv --boresight 1,2)
cli_test(flight-import-missing-log 1 "/nonexistent/log.ulg: no such file" ${CLI} flight import
         --frames ${IMPORT}/ok --log /nonexistent/log.ulg ${import_args} --time-offset-s 2.5)
set_tests_properties(cli.flight-import-missing-log PROPERTIES FIXTURES_REQUIRED demo_flight)
# The estimated offset on a PX4 log: the field flight of tests/support/importcase.h (camera 2.5 s behind GPS).
add_test(NAME cli.flight-import-ulog-setup COMMAND $<TARGET_FILE:spectramap_make_import_case> ${WORK}/import_ulog)
set_tests_properties(cli.flight-import-ulog-setup PROPERTIES FIXTURES_SETUP import_ulog)
cli_test(flight-import-ulog-offset 0
         "Clock: +time offset 2.500 s [+]- 0.00[0-9] s [(]estimated from 12 of 12 camera GPS fixes, residual RMS 0.0[0-9] m"
         ${CLI} flight import --frames ${WORK}/import_ulog/frames --log ${WORK}/import_ulog/log.ulg)
cli_test(flight-import-ulog-frames 0 "Frames: +12 frames kept, none left out" ${CLI} flight import
         --frames ${WORK}/import_ulog/frames --log ${WORK}/import_ulog/log.ulg --out ${WORK}/import_ulog/flight.json)
cli_test(flight-import-ulog-format 0 "Log: +PX4 ULog" ${CLI} flight import --frames ${WORK}/import_ulog/frames
         --log ${WORK}/import_ulog/log.ulg --out ${WORK}/import_ulog/f2.json)
cli_test(flight-import-ulog-no-dem 0 "Ground: +flat at the take-off elevation [(]no --dem[)]" ${CLI} flight import
         --frames ${WORK}/import_ulog/frames --log ${WORK}/import_ulog/log.ulg --out ${WORK}/import_ulog/f3.json)
cli_test(flight-import-ulog-missing-dem 1 "/nonexistent/dem.tif" ${CLI} flight import
         --frames ${WORK}/import_ulog/frames --log ${WORK}/import_ulog/log.ulg --dem /nonexistent/dem.tif
         --out ${WORK}/import_ulog/f4.json)
set_tests_properties(cli.flight-import-ulog-offset cli.flight-import-ulog-frames cli.flight-import-ulog-format
                     cli.flight-import-ulog-no-dem cli.flight-import-ulog-missing-dem
                     PROPERTIES FIXTURES_REQUIRED import_ulog)
# demo-data --terrain: the field team's folder (frames with the camera's time and GPS only, 2.5 s behind GPS,
# the drone's PX4 log, the DEM) imported with and without the DEM, processed and compared with the truth. With
# the DEM every class keeps an IoU >= 0.9 and the edges sit within a GSD (0.12 m: mean, median and p90; the
# footprints follow the frame edges' curved ground path, so no unseen ground counts as edges); flat ground at
# the take-off elevation loses the crop rows on the hill and the soil by the bank's west end (figures:
# docs/flight-track.md).
set(TERRAIN ${WORK}/demo-terrain)
cli_test(demo-terrain-data 0 "field record: camera record .*telemetry[.]csv [(]camera clock 2[.]500 s behind GPS[)], drone log .*log[.]ulg, DEM .*dem[.]tif"
         ${CLI} demo-data --terrain --frames 12 --out ${TERRAIN})
set_tests_properties(cli.demo-terrain-data PROPERTIES FIXTURES_SETUP demo_terrain)
cli_test(demo-terrain-import-dem 0 "Clock: +time offset 2[.]50[01] s [+]- 0[.]00[0-9] s [(]estimated from 12 of 12 camera GPS fixes"
         ${CLI} flight import --frames ${TERRAIN}/frames --log ${TERRAIN}/log.ulg --dem ${TERRAIN}/dem.tif
         --camera-fov-deg 35 --out ${TERRAIN}/imported_dem.json)
cli_test(demo-terrain-import-flat 0 "Ground: +flat at the take-off elevation [(]no --dem[)]"
         ${CLI} flight import --frames ${TERRAIN}/frames --log ${TERRAIN}/log.ulg --camera-fov-deg 35
         --out ${TERRAIN}/imported_flat.json)
set_tests_properties(cli.demo-terrain-import-dem PROPERTIES FIXTURES_REQUIRED demo_terrain
                     FIXTURES_SETUP demo_terrain_import_dem)
set_tests_properties(cli.demo-terrain-import-flat PROPERTIES FIXTURES_REQUIRED demo_terrain
                     FIXTURES_SETUP demo_terrain_import_flat)
foreach(ground dem flat)
  cli_test(demo-terrain-process-${ground} 0 "12 of 12 frames" ${CLI} process --flight ${TERRAIN}/imported_${ground}.json
           --library ${TERRAIN}/library.json --out ${TERRAIN}/map_${ground}.gpkg)
  set_tests_properties(cli.demo-terrain-process-${ground} PROPERTIES FIXTURES_REQUIRED demo_terrain_import_${ground}
                       FIXTURES_SETUP demo_terrain_map_${ground})
endforeach()
set(terrain_classes crop grass bare-soil concrete water wood-pile blue-tarp)
foreach(class ${terrain_classes})
  string(REPLACE "-" " " class_name ${class})
  cli_test(demo-terrain-iou-dem-${class} 0 "^${class_name} +(0[.]9[0-9]{2}|1[.]000) " ${CLI} evaluate-map
           --map ${TERRAIN}/map_dem.gpkg --truth ${TERRAIN}/truth.tif)
  set_tests_properties(cli.demo-terrain-iou-dem-${class} PROPERTIES FIXTURES_REQUIRED demo_terrain_map_dem)
endforeach()
cli_test(demo-terrain-edges-dem 0 "edge error mean 0[.](0[0-9]{2}|1[01][0-9]|120) m, median 0[.]0[0-9]{2} m, p90 0[.](0[0-9]{2}|1[01][0-9]) m"
         ${CLI} evaluate-map --map ${TERRAIN}/map_dem.gpkg --truth ${TERRAIN}/truth.tif)
set_tests_properties(cli.demo-terrain-edges-dem PROPERTIES FIXTURES_REQUIRED demo_terrain_map_dem)
# Without the DEM: the crop on the hill and the soil by the bank fall well below (0.49 and 0.58 on this flight).
foreach(class crop bare-soil)
  string(REPLACE "-" " " class_name ${class})
  cli_test(demo-terrain-iou-flat-${class} 0 "^${class_name} +0[.][0-7][0-9]{2} " ${CLI} evaluate-map
           --map ${TERRAIN}/map_flat.gpkg --truth ${TERRAIN}/truth.tif)
  set_tests_properties(cli.demo-terrain-iou-flat-${class} PROPERTIES FIXTURES_REQUIRED demo_terrain_map_flat)
endforeach()
# live takes the terrain as process does: a replayed flight's own "dem", or --dem over a flight imported without
# one (its heights above ground then come from the altitudes minus the DEM); both maps keep the edges within a
# GSD. Before, live ignored the flight's DEM and had no --dem.
cli_test(demo-terrain-live-dem 0 "terrain: .*dem[.]tif" ${CLI} live --flight ${TERRAIN}/imported_dem.json
         --library ${TERRAIN}/library.json --fast --queue 20 --out ${TERRAIN}/live_dem.gpkg)
set_tests_properties(cli.demo-terrain-live-dem PROPERTIES FIXTURES_REQUIRED demo_terrain_import_dem
                     FIXTURES_SETUP demo_terrain_live_dem)
cli_test(demo-terrain-live-given-dem 0 "terrain: .*dem[.]tif" ${CLI} live --flight ${TERRAIN}/imported_flat.json
         --dem ${TERRAIN}/dem.tif --library ${TERRAIN}/library.json --fast --queue 20
         --out ${TERRAIN}/live_given_dem.gpkg)
set_tests_properties(cli.demo-terrain-live-given-dem PROPERTIES FIXTURES_REQUIRED demo_terrain_import_flat
                     FIXTURES_SETUP demo_terrain_live_given_dem)
foreach(run dem given_dem)
  string(REPLACE "_" "-" run_name ${run})
  cli_test(demo-terrain-live-edges-${run_name} 0
           "edge error mean 0[.](0[0-9]{2}|1[01][0-9]|120) m, median 0[.]0[0-9]{2} m, p90 0[.](0[0-9]{2}|1[01][0-9]) m"
           ${CLI} evaluate-map --map ${TERRAIN}/live_${run}.gpkg --truth ${TERRAIN}/truth.tif)
  set_tests_properties(cli.demo-terrain-live-edges-${run_name} PROPERTIES FIXTURES_REQUIRED demo_terrain_live_${run})
endforeach()
cli_test(demo-terrain-live-bad-dem 1 "README[.]md: .*not a raster" ${CLI} live --flight ${TERRAIN}/imported_flat.json
         --dem ${PROJECT_SOURCE_DIR}/README.md --library ${TERRAIN}/library.json --fast --out ${TERRAIN}/live_bad.gpkg)
set_tests_properties(cli.demo-terrain-live-bad-dem PROPERTIES FIXTURES_REQUIRED demo_terrain_import_flat)
cli_test(flight-no-action 2 "flight wants an action: import" ${CLI} flight)
