#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan+UBSan) and runs each for
# SECONDS (default 20) from a seed corpus of small pictures we write ourselves
# plus, when present, ../shared's encodings. Skips with a message without clang.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz: clang++ not found; skipping the fuzzers"
  exit 0
fi
# CAPICT_FUZZ_FLAGS: the build's optimisation and debug flags (scripts/test.sh
# sets -O1 to share this build with its sanitizer tests; -O2 runs faster).
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${CAPICT_FUZZ_FLAGS:--O2 -gline-tables-only -DNDEBUG}" -DCAPICT_FUZZ=ON -DCAPICT_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc 2>/dev/null || echo 2)" --target picture_reader_fuzz spectral_picture_fuzz data_file_fuzz font_fuzz scene_parser_fuzz octree_fuzz mesh_file_fuzz wavefront_fuzz generator_args_fuzz cal_fuzz rif_fuzz bsdf_fuzz
corpus=build-fuzz/corpus/picture
mkdir -p "$corpus"
if [ -d ../shared/radiance-test/encodings ]; then
  for f in base flat oldrle rot_cw xyze; do cp -f "../shared/radiance-test/encodings/$f.hdr" "$corpus/" 2>/dev/null || true; done
fi
printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 2\n\x80\x80\x80\x81\x80\x80\x80\x81\x01\x01\x01\x02' > "$corpus/tiny.hdr"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/rad/fuzz/picture_reader_fuzz -max_total_time="$seconds" \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The hyperspectral picture reader, seeded with our reference pictures (and
# genssky's sky) and
# small ones (flat bytes, and run-length scanlines at three components).
corpus=build-fuzz/corpus/spectral
mkdir -p "$corpus"
cp -f rad/testdata/radiance/spec_*.hsr tests/data/patterns/*.hsr "$corpus/"
printf '#?RADIANCE\nNCOMP=4\nWAVELENGTH_SPLITS= 780 588 480 380\nFORMAT=Radiance_spectra\n\n-Y 2 +X 2\n\x80\x40\x20\x10\x81\x01\x02\x03\x80\x7f\0\0\0\0\0\xff\xff\xff\xff\x90' > "$corpus/tiny.hsr"
printf '#?RADIANCE\nNCOMP=3\nFORMAT=Radiance_spectra\n\n-Y 1 +X 2\n\x80\x80\x80\x81\x01\x01\x01\x01' > "$corpus/three.hsr"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/rad/fuzz/spectral_picture_fuzz -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The data file reader, seeded with our reference data files and small ones.
corpus=build-fuzz/corpus/data
mkdir -p "$corpus"
cp -f rad/testdata/radiance/*.dat "$corpus/"
printf '2\n3 1 3\n0 0 2  -1 4\n1 2 3 4 5 6 # c\n' > "$corpus/tiny.dat"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/rad/fuzz/data_file_fuzz -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The font reader and text layout, seeded with our test font.
corpus=build-fuzz/corpus/font
mkdir -p "$corpus"
cp -f rad/testdata/radiance/tiny.fnt "$corpus/"
printf '# f\n32 0\n65 4 10 10 200 10 200 200 10 200\n' > "$corpus/box.fnt"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/rad/fuzz/font_fuzz -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The scene parser (shell commands and file reads refused inside the fuzzer),
# seeded with the shared scenes when present and our own test scenes.
corpus=build-fuzz/corpus/scene
mkdir -p "$corpus"
if [ -d ../shared/scenes ]; then
  for f in ../shared/scenes/*/*.rad; do head -c 16384 "$f" > "$corpus/$(basename "$f")"; done
else
  echo "fuzz: ../shared/scenes absent; seeding the scene parser with tests/data only"
fi
for f in tests/data/scenes/*.rad tests/data/scenes/sub/*.rad; do cp -f "$f" "$corpus/" 2>/dev/null || true; done
printf 'void plastic p 0 0 5 1 1 1 0 0\n!genbox p b 1 1 1 -r .1 | xform -a 2 -rz 45\np alias q p\n' > "$corpus/tiny.rad"
printf '!gensky 3 21 12:30EST +s -a 40 -o 75 -y 2024\n!gensky -ang 50 30 -B 100 -i | xform -rz 9\n' > "$corpus/gensky.rad"
printf '!gendaylit 6 21 5.1 -W 300 80 -i 60 -a 50\n!gendaylit -ang 40 20 -L 50000 9000 -C -O 2\n' > "$corpus/gendaylit.rad"
printf 'void plastic m 0 0 5 1 1 1 0 0\n!genprism m p 3 0 0 1 0 0 1 -r .1 | xform -rz 30\n!genworm m w t 0 0 .1 4\n!genrev m r t 1+t 3 -s\n!gensurf m s s t s*t 2 2 -s\n' > "$corpus/generators.rad"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/parser/fuzz/scene_parser_fuzz -max_total_time="$seconds" -max_len=16384 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The octree reader, seeded with the octrees real oconv made (recorded
# files, frozen; tests/data/octree/README.md).
corpus=build-fuzz/corpus/octree
mkdir -p "$corpus"
cp -f tests/data/octree/*.oct "$corpus/"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/parser/fuzz/octree_fuzz -max_total_time="$seconds" -max_len=8192 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The .rtm mesh reader, seeded with the meshes real obj2mesh made for the
# conformance scenes (normals, uv, per-triangle materials).
corpus=build-fuzz/corpus/mesh
mkdir -p "$corpus"
cp -f tests/data/meshes/*.rtm "$corpus/"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/parser/fuzz/mesh_file_fuzz -max_total_time="$seconds" -max_len=16384 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The OBJ reader and obj2mesh's conversion, seeded with our OBJ files.
corpus=build-fuzz/corpus/wavefront
mkdir -p "$corpus"
for f in tests/data/meshes/*.obj; do head -c 8192 "$f" > "$corpus/$(basename "$f")"; done
ASAN_OPTIONS=detect_leaks=1 build-fuzz/octree/fuzz/wavefront_fuzz -max_total_time="$seconds" -max_len=8192 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The generators' command lines (parser/fuzz/generator_args_fuzz.cpp: the
# first byte picks the program and its counts, '0' to '3' genprism, genrev,
# genworm, gensurf with counts of 5; then one word a line, "--", standard
# input).
corpus=build-fuzz/corpus/generators
mkdir -p "$corpus"
printf '04\n0\n0\n1\n0\n1\n1\n0\n1\n-r\n.1\n-l\n.2\n0\n1' > "$corpus/prism.txt"
printf '0-\n-c\n--\n0 0 1 0 1 1 x' > "$corpus/prism_stdin.txt"
printf '1sin(2*PI*t)\n2+cos(2*PI*t)\n8\n-s\n-e\nk=2' > "$corpus/rev.txt"
printf '20\n5*sin(t)\n5*cos(t)\nbezier(.1,.4,.2,.1,t)\n3\n-e\nf(t)=1/t' > "$corpus/worm.txt"
printf '3s\nt\n-\n2\n3\n-s\n-o\n--\n1 2 3 4 5 6 7 8 9 10 11 12' > "$corpus/surf_data.txt"
printf '7s\nt\ns*t\n2\n3\n-s\n-i\n-e\nvalid(s,t)=s-.3' > "$corpus/surf.txt"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/parser/fuzz/generator_args_fuzz -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The function language, seeded with small function files of our own.
corpus=build-fuzz/corpus/cal
mkdir -p "$corpus"
printf 'x = 2 ^ -y + if(Dx - .5, sin(PI / 4), select(2, 1, Dy));\ny : 3;\n' > "$corpus/vars.cal"
printf '{ a {nested} comment }\nf(a, b) = if(a, f(a - 1, b) * b, 1);\nx = f(3, 2) + arg(0);\n' > "$corpus/func.cal"
printf 'g(h, v) = h(v) + rand(v);\nsq(t) = t * t;\nx = g(sq, 1.5e-1) + floor(Dz) + atan2(Dy, Dx);\n' > "$corpus/pass.cal"
# Global file, NUL, file in context f, NUL, expression in context f.
printf 'sq(x) : x*x; k = 1; h`P. = 2;\0k = 3; `v = sq(k) + k` + h`P.; $2 = $1 * noise3(Dx, Dy, 1);\0v + hf(1, 2) + fnoise3(1, 2, $3)' > "$corpus/contexts.cal"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/cal/fuzz/cal_fuzz -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The BSDF XML reader, seeded with our Klems and tensor-tree files (the small
# quarter-basis and Lambertian-tree ones whole, the others' first 16 KB) and
# tiny files of our own (a Klems matrix, a TensorTree3 and a TensorTree4).
corpus=build-fuzz/corpus/bsdf
mkdir -p "$corpus"
cp -f bsdf/testdata/quarter_rows.xml bsdf/testdata/lambert_tt3.xml "$corpus/"
for f in bsdf/testdata/clear_glazing.xml bsdf/testdata/diffusing.xml bsdf/testdata/frosted_tt3.xml bsdf/testdata/aniso_tt4.xml; do
  head -c 16384 "$f" > "$corpus/$(basename "$f")"
done
tree_head='<WindowElement><Optical><Layer><DataDefinition><IncidentDataStructure>'
tree_block='</IncidentDataStructure></DataDefinition><WavelengthData><Wavelength>Visible</Wavelength><WavelengthDataBlock><WavelengthDataDirection>Transmission Front</WavelengthDataDirection><AngleBasis>LBNL/Shirley-Chiu</AngleBasis><ScatteringData>'
tree_tail='</ScatteringData></WavelengthDataBlock></WavelengthData></Layer></Optical></WindowElement>'
printf '%sTensorTree3%s{{1 2 3 4 5 6 7 8},{0},{.5},{0},{{1}{2}{3}{4}{5}{6}{7}{8}},{0},{3},{0}}%s' "$tree_head" "$tree_block" "$tree_tail" > "$corpus/tiny_tt3.xml"
printf '%sTensorTree4%s{{1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16}{0}{2}{0}{3}{0}{4}{0}{5}{0}{6}{0}{7}{0}{8}{.1}}%s' "$tree_head" "$tree_block" "$tree_tail" > "$corpus/tiny_tt4.xml"
printf '<WindowElement><Optical><Layer><DataDefinition><IncidentDataStructure>Rows</IncidentDataStructure><AngleBasis><AngleBasisName>b</AngleBasisName><AngleBasisBlock><nPhis>1</nPhis><ThetaBounds><UpperTheta>40</UpperTheta></ThetaBounds></AngleBasisBlock><AngleBasisBlock><nPhis>2</nPhis><ThetaBounds><LowerTheta>40</LowerTheta><UpperTheta>90</UpperTheta></ThetaBounds></AngleBasisBlock></AngleBasis></DataDefinition><WavelengthData><Wavelength>Visible</Wavelength><WavelengthDataBlock><WavelengthDataDirection>Transmission Back</WavelengthDataDirection><ColumnAngleBasis>b</ColumnAngleBasis><RowAngleBasis>b</RowAngleBasis><ScatteringData>1,2,3 4 5 6 7 8 9</ScatteringData></WavelengthDataBlock></WavelengthData></Layer></Optical></WindowElement>' > "$corpus/tiny.xml"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/bsdf/fuzz/bsdf_fuzz -max_total_time="$seconds" -max_len=16384 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12

# The .rif reader and rad's options, views and steps (rif/fuzz/rif_fuzz.cpp),
# seeded with .rif files of our own.
corpus=build-fuzz/corpus/rif
mkdir -p "$corpus"
printf 'scene= a.rad n.rad\nZONE= I 0 6 0 4 0 3\nQUAL= H\nDET= L\nVAR= M\nPEN= T\nIND= 2\nEXP= +1\nAMB= t.amb\nview= a -vp 1 1 1\nview= xyZa -vh 90\nrender= -dj .5\n' > "$corpus/room.rif"
printf 'scene= s.rad\nillum= w.rad\nmaterials= m.mat\nUP= -Y\nZONE= E 0 1 0 1 0 1\nRES= 100 50 1.5\nREPORT= 1 e.txt\nOPTFILE= o.opt\nRAWFILE= r\nZFILE= z\nrpict= tpict -pj 0\npfilt= -h 2\noconv= -f\nview= Zl\nview= -vf v.vf\n' > "$corpus/all.rif"
printf 'OCTREE= n.oct\nQUAL=M\nview= b\\\n -vp 0 0 0 # c\nPGMAP= g.pm 1000 50\nPICT= "p q"\n' > "$corpus/escapes.rif"
ASAN_OPTIONS=detect_leaks=1 build-fuzz/rif/fuzz/rif_fuzz -max_total_time="$seconds" -max_len=4096 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=10 -print_final_stats=1 "$corpus" 2>&1 | tail -n 12
