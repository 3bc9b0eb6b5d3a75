#!/usr/bin/env bash
# make_bad_inputs.sh DEMO_DIR OUT_DIR: writes the broken files of docs/bad-input.md into OUT_DIR
# (cubes, libraries, spectra) and broken flights into DEMO_DIR (next to the demo flight's cubes, so that only
# the broken field is wrong). The CLI tests then check each one's message and exit code.
set -euo pipefail
demo="$1"; out="$2"
rm -rf "$out" && mkdir -p "$out"
cd "$out"

# ENVI header for SAMPLES LINES BANDS DATATYPE, plus extra lines.
header() {
  printf 'ENVI\nsamples = %s\nlines = %s\nbands = %s\nheader offset = 0\nfile type = ENVI Standard\n' "$1" "$2" "$3"
  printf 'data type = %s\ninterleave = bip\nbyte order = 0\n' "$4"
  shift 4
  for line in "$@"; do printf '%s\n' "$line"; done
}
wl4='wavelength = {450, 550, 650, 750}'
units='wavelength units = Nanometers'

header 4 3 2 1 > truncated.hdr;            head -c 19 /dev/zero > truncated.img     # 24 bytes described
header 4 3 2 1 > oversized.hdr;            head -c 100 /dev/zero > oversized.img
header 2 2 4 77 "$units" "$wl4" > datatype.hdr; head -c 16 /dev/zero > datatype.img
header 2 2 0 1 > zerobands.hdr;            : > zerobands.img
header 2 2 4 1 "wavelength units = furlongs" "$wl4" > units.hdr; head -c 16 /dev/zero > units.img
header 2 2 4 1 "$units" 'wavelength = {450, 550, 650}' > wlcount.hdr; head -c 16 /dev/zero > wlcount.img
header 2 2 4 1 'band names = {red, green, blue}' > bandnames.hdr; head -c 16 /dev/zero > bandnames.img
header 2 2 4 1 "$wl4" 'wavelength units = Unknown' > nounits.hdr; head -c 16 /dev/zero > nounits.img
sed 's/{450, 550, 650, 750}/{0.45, 12, 450, 2500}/' nounits.hdr > ambiguousunits.hdr; cp nounits.img ambiguousunits.img
# A 1 x 1 cube of 4 float32 bands and a 2 x 2 one whose samples are NaN and infinite (and one good pixel).
header 1 1 4 4 "$units" "$wl4" > one.hdr; printf '\x00\x00\x80\x3e\x00\x00\x00\x3f\x00\x00\x40\x3f\x00\x00\x80\x3f' > one.img
header 2 2 4 4 "$units" "$wl4" > nan.hdr
{ for i in 1 2 3 4; do printf '\x00\x00\xc0\x7f'; done      # NaN
  for i in 1 2 3 4; do printf '\x00\x00\x80\x7f'; done      # +Inf
  for i in 1 2 3 4; do printf '\x00\x00\x80\xff'; done      # -Inf
  printf '\x00\x00\x80\x3e\x00\x00\x00\x3f\x00\x00\x40\x3f\x00\x00\x80\x3f'; } > nan.img
printf 'not a raster at all\n' > garbage.img
# Header values the ENVI format does not define, one field each (the data file fits the rest).
header 2 2 2 1 | sed 's/^interleave = bip$/interleave = xyz/' > interleave.hdr; head -c 8 /dev/zero > interleave.img
header 2 2 2 7 > datatype7.hdr;            head -c 8 /dev/zero > datatype7.img
header 2 2 2 1 | sed 's/^byte order = 0$/byte order = 3/' > byteorder.hdr;    head -c 8 /dev/zero > byteorder.img
header 2 2 2 1 | sed 's/^header offset = 0$/header offset = -4/' > offset.hdr; head -c 8 /dev/zero > offset.img
header 4294967297 2 2 1 > samples64.hdr;   head -c 4 /dev/zero > samples64.img   # 2^32 + 1, cut to 32 bits: 1
# Label rasters stored as float32 (as many tools write them): 2 x 1 pixels, the second one 1.5, -1 or 70000;
# a good 1 x 1 one (label 1, for one.hdr) and truth-names files for it, one with a line that is no id,name.
header 2 1 1 4 > halflabel.hdr;  printf '\x00\x00\x80\x3f\x00\x00\xc0\x3f' > halflabel.img
header 2 1 1 4 > neglabel.hdr;   printf '\x00\x00\x80\x3f\x00\x00\x80\xbf' > neglabel.img
header 2 1 1 4 > biglabel.hdr;   printf '\x00\x00\x80\x3f\x00\xb8\x88\x47' > biglabel.img
header 1 1 1 4 > floatlabel.hdr; printf '\x00\x00\x80\x3f' > floatlabel.img
printf 'id,name\n1,grass\n' > names.csv
printf 'id,name\n1,grass\ngrass;2\n' > badnames.csv
# Band masks on one.img's 1 x 1 x 4 samples: every band bad in the bbl, a bbl one entry short, one bad band;
# and a cube whose every sample is the no-data value -32768 (float32 0xc7000000).
header 1 1 4 4 "$units" "$wl4" 'bbl = {0, 0, 0, 0}' > allbad.hdr; cp one.img allbad.img
header 1 1 4 4 "$units" "$wl4" 'bbl = {1, 1, 1}' > bblcount.hdr; cp one.img bblcount.img
header 1 1 4 4 "$units" "$wl4" 'bbl = {1, 1, 0, 1}' > onebadband.hdr; cp one.img onebadband.img
header 1 1 4 4 "$units" "$wl4" 'data ignore value = -32768' > allnodata.hdr
for i in 1 2 3 4; do printf '\x00\x00\x00\xc7'; done > allnodata.img
# Special files: FIFOs as a cube's data file, as its header and as a library; a folder as a header.
header 2 2 2 1 > fifodata.hdr;             mkfifo fifodata.img
head -c 8 /dev/zero > fifoheader.img;      mkfifo fifoheader.hdr
mkfifo fifo.json
head -c 24 /dev/zero > folderheader.img;   mkdir folderheader.hdr
# VRTs: one reading /etc/passwd as a raw raster, one wrapping a real cube.
cat > passwd.vrt <<'VRT'
<VRTDataset rasterXSize="8" rasterYSize="1">
  <VRTRasterBand dataType="Byte" band="1" subClass="VRTRawRasterBand">
    <SourceFilename relativetoVRT="0">/etc/passwd</SourceFilename>
    <ImageOffset>0</ImageOffset><PixelOffset>1</PixelOffset><LineOffset>8</LineOffset>
  </VRTRasterBand>
</VRTDataset>
VRT
cat > wrap.vrt <<'VRT'
<VRTDataset rasterXSize="1" rasterYSize="1">
  <VRTRasterBand dataType="Float32" band="1">
    <SimpleSource><SourceFilename relativeToVRT="1">one.img</SourceFilename><SourceBand>1</SourceBand></SimpleSource>
  </VRTRasterBand>
</VRTDataset>
VRT
# A VRT over a /vsicurl/ URL: refused even with --allow-vrt (its source is no local file).
sed 's#<SourceFilename relativeToVRT="1">one.img#<SourceFilename relativeToVRT="0">/vsicurl/http://127.0.0.1:9/x.tif#' wrap.vrt > vsisource.vrt
# Vector files given as a map: an OGR VRT over /etc/passwd, a FIFO, a folder.
printf '<OGRVRTDataSource><OGRVRTLayer name="features"><SrcDataSource>/etc/passwd</SrcDataSource></OGRVRTLayer></OGRVRTDataSource>\n' > map.vrt
mkfifo fifomap.gpkg
mkdir foldermap.gpkg
# A cube whose file name is not UTF-8 (Latin-1 "café").
cp one.hdr "caf"$'\xe9'".hdr"; cp one.img "caf"$'\xe9'".img"

# Libraries.
lib() { printf '{"format": "spectramap-library", "version": %s, "classes": [%s]}\n' "$1" "$2"; }
cls() { printf '{"id": %s, "name": "%s", "colour": "#20a020", "spectra": [{"wavelengthsNm": %s, "values": %s}]}' "$@"; }
lib 1 "$(cls 1 grass '[450, 550, 650, 750]' '[0.25, 0.5, 0.75, 1.0]')" > good.json
lib 1 '' > empty.json
lib 1 "$(cls 1 grass '[450, 550, 650, 750]' '[0.1, 0.2, 0.3, 0.4]'), $(cls 2 grass '[450, 550, 650, 750]' '[0.4, 0.3, 0.2, 0.1]')" > duplicate.json
lib 1 "$(cls 1 swir '[1500, 1600, 1700]' '[0.1, 0.2, 0.3]')" > nooverlap.json
lib 1 "$(cls 1 grass '[450, 550, 650, 750]' '[0.1, 0.2, 0.3]')" > countmismatch.json
lib 1 "$(cls 1 grass '[450, 550, 650, 750]' '[1e308, 1e308, 1e308, 1e308]')" > huge.json
lib 1 "$(cls 1 grass '[450, 550, 650, 750]' '[0.1, NaN, 0.3, 0.4]')" > nanvalue.json
lib 7 '' > newer.json
head -c 60 good.json > truncated.json
printf 'name,450,550,650\ngrass,0.1,0.2,0.3\nsoil,0.2,0.3\n' > ragged.csv
printf 'Name: grass\nX Units: Wavelength (micrometers)\nY Units: Reflectance (percent)\nNumber of X Values: 4\n\n0.45 10\n0.55 20\n' > truncated.spectrum.txt

# Broken flights beside the demo flight's cubes: one field changed each.
flight="$demo/flight.json"
python3 - "$flight" "$demo" <<'PY'
import json, sys
flight, demo = sys.argv[1], sys.argv[2]
base = json.load(open(flight))
def variant(name, change):
    f = json.loads(json.dumps(base))
    change(f)
    json.dump(f, open(f"{demo}/bad_{name}.json", "w"), indent=1)
variant("no_gps", lambda f: f["frames"][0].pop("latitudeDeg"))
variant("lat_range", lambda f: f["frames"][1].__setitem__("latitudeDeg", 95.0))
variant("lon_range", lambda f: f["frames"][0].__setitem__("longitudeDeg", -200.0))
variant("height", lambda f: f["frames"][0].__setitem__("heightAglM", -40.0))
variant("fov0", lambda f: f["camera"].__setitem__("fovDeg", 0))
variant("fov180", lambda f: f["frames"][0].__setitem__("fovDeg", 180))
variant("time_order", lambda f: f["frames"].reverse())
variant("no_cube", lambda f: f["frames"][1].__setitem__("cube", "frames/missing.img"))
variant("no_zone", lambda f: f["frames"][0].__setitem__("timeUtc", "2024-04-18T16:30:00"))
variant("newer", lambda f: f.__setitem__("version", 9))
variant("bands", lambda f: f["camera"].__setitem__("bands", f["camera"]["bands"] + 1))
variant("height_1e9", lambda f: f["frames"][0].__setitem__("heightAglM", 1e9))
variant("fov_179_9", lambda f: f["frames"][0].__setitem__("fovDeg", 179.9))
# The flight moved onto the antimeridian: frame centres 1 m west of 180 degrees, footprints across it.
def antimeridian(f):
    lon = sum(fr["longitudeDeg"] for fr in f["frames"]) / len(f["frames"])
    for fr in f["frames"]:
        fr["longitudeDeg"] = fr["longitudeDeg"] - lon + 180 - 1e-5
variant("antimeridian", antimeridian)
PY

# Broken telemetry tables (a folder each, beside the demo's cubes): one row with one problem.
telemetry() {  # FOLDER EXTRA_COLUMNS ROW
  mkdir -p "$demo/$1"
  printf 'cube,time_utc,latitude_deg,longitude_deg,altitude_m,height_agl_m,heading_deg,fov_deg%s\n%s\n' "$2" "$3" \
    > "$demo/$1/telemetry.csv"
}
frame0="$demo/frames/frame_000.img,2024-04-18T16:30:00Z"
telemetry tele_comma "" "$frame0,30,63,-96.48,130,40,0,35"   # a decimal comma: one cell too many
telemetry tele_duplicate ",latitude_deg" "$frame0,30.63,-96.48,130,40,0,35,31"
telemetry tele_nan_id ",id" "$frame0,30.63,-96.48,130,40,0,35,NaN"
telemetry tele_latitude "" "$frame0,95,-96.48,130,40,0,35"
# A copy of the demo flight, for outputs that name one of its files (refused; the copy keeps the demo safe).
cp -r "$demo" "$out/flight"
echo "bad inputs written to $out and $demo/bad_*.json"
