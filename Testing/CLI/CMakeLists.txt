# Command-line tests: exit status and messages of `metricfields` subcommands.
# mf_cli_test(<name> CODE <exit code> [STDOUT <regex>] [STDERR <regex>] [DEPENDS <test>...]
#             [EXISTS <file>...] [ABSENT <file>...]
#             ARGS <arguments...>)   (run in ${MF_CLI_WORK}; the data folder is ${MF_DATA})
# EXISTS / ABSENT: files (relative to ${MF_CLI_WORK}) that must / must not be there afterwards.
set(MF_CLI_WORK "${CMAKE_CURRENT_BINARY_DIR}/work")
set(MF_DATA "${METRICFIELDS_DATA_DIR}")
function(mf_cli_test name)
  cmake_parse_arguments(T "" "CODE;STDOUT;STDERR" "ARGS;DEPENDS;EXISTS;ABSENT" ${ARGN})
  if(T_UNPARSED_ARGUMENTS)
    # A ';' inside a regex splits it into a list: the test would check only the part before it.
    message(FATAL_ERROR "mf_cli_test(${name}): stray arguments '${T_UNPARSED_ARGUMENTS}' "
      "(a ';' in a STDOUT/STDERR regex? use '.' instead)")
  endif()
  string(REPLACE ";" "|" arguments "${T_ARGS}")
  string(REPLACE ";" "|" exists "${T_EXISTS}")
  string(REPLACE ";" "|" absent "${T_ABSENT}")
  add_test(NAME cli.${name} COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:metricfields>"
    "-DARGUMENTS=${arguments}" "-DCODE=${T_CODE}"
    "-DSTDOUT_REGEX=${T_STDOUT}" "-DSTDERR_REGEX=${T_STDERR}" "-DWORKDIR=${MF_CLI_WORK}"
    "-DEXISTS=${exists}" "-DABSENT=${absent}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake")
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli")
  if(T_DEPENDS)
    list(TRANSFORM T_DEPENDS PREPEND "cli.")
    set_tests_properties(cli.${name} PROPERTIES DEPENDS "${T_DEPENDS}")
  endif()
endfunction()

mf_cli_test(help CODE 0 STDOUT "Commands:.*mesh" ARGS --help)
mf_cli_test(unknown-command CODE 2 STDERR "unknown command 'frobnicate'" ARGS frobnicate)
mf_cli_test(mesh.help CODE 0 STDOUT "--max-volume" ARGS mesh --help)
mf_cli_test(mesh.box CODE 0 STDOUT "mesh: [0-9]+ points, [0-9]+ tets"
  ARGS mesh --box 0 0 0 1 1 1 --max-volume 0.001 -o cube.vtu)
mf_cli_test(mesh.surface CODE 0 STDOUT "tets"
  ARGS mesh ${MF_DATA}/fandisk.off --max-volume 0.05 -o fandisk.vtu)
mf_cli_test(mesh.flat-box CODE 2 STDERR "axis 2 has \\[1, 1\\]"
  ARGS mesh --box 0 0 1 1 1 1 -o flat.vtu)
# An output that is a directory is refused before the work (it used to fail at the rename, after
# it). The regex's '.' stands for the message's ';', which would split the CMake list.
mf_cli_test(mesh.output-is-a-directory CODE 1
  STDERR "the output '${MF_CLI_WORK}' is a directory. -o names the file to write"
  ARGS mesh --box 0 0 0 1 1 1 -o ${MF_CLI_WORK})
# run's -o naming a file is refused before the meshing, --dry-run included (it failed only when
# the folder was made: "cannot create the output folder ...: Not a directory"); the file stays.
mf_cli_test(run.output-is-a-file CODE 1
  STDERR "the output 'cube.vtu' is a file. run's -o names the folder to write"
  DEPENDS mesh.box EXISTS cube.vtu
  ARGS run --box 0 0 0 1 1 1 --preset constant --depth 1 --dry-run -o cube.vtu)
# A repeated option would silently replace the first value: refused, nothing written.
mf_cli_test(run.repeated-option CODE 2 STDERR "option --depth is given twice: give it once"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --depth 1 --depth 2 -o x)
mf_cli_test(run.repeated-output CODE 2 STDERR "option -o is given twice: give it once"
  ABSENT x y ARGS run --box 0 0 0 1 1 1 --preset constant --depth 1 -o x -o y)
mf_cli_test(mesh.missing-value CODE 2 STDERR "--box needs 6 values" ARGS mesh --box 0 0 -o x.vtu)
mf_cli_test(mesh.missing-output CODE 2 STDERR "missing required option -o"
  ARGS mesh --box 0 0 0 1 1 1)
mf_cli_test(mesh.missing-file CODE 1 STDERR "cannot open 'nonexistent.stl'"
  ARGS mesh nonexistent.stl -o x.vtu)
mf_cli_test(mesh.wrong-extension CODE 1 STDERR "should have the extension .vtu"
  ARGS mesh --box 0 0 0 1 1 1 --max-volume 0.1 -o x.vti)

# transport / coefficients (values are checked in Testing/Cxx/Filters/TestRotationCoefficients)
mf_cli_test(transport.help CODE 0 STDOUT "--segments" ARGS transport --help)
mf_cli_test(coefficients.help CODE 0 STDOUT "--depth" ARGS coefficients --help)
mf_cli_test(coefficients.mesh CODE 0 STDOUT "mesh:"
  ARGS mesh --box 0 0 0 1 1 1 --max-volume 0.01 -o coeff-cube.vtu)
mf_cli_test(coefficients.metric CODE 0 STDOUT "metric:" DEPENDS coefficients.mesh
  ARGS metric coeff-cube.vtu --preset layers2d --k 10 -o coeff-cube-l2d.vtu)
mf_cli_test(coefficients.depth1 CODE 0 STDOUT "coefficients: 4 x 4 x 4 voxels, 64 inside, 0 invalid"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --depth 1 -o coeff.vti)
mf_cli_test(coefficients.scheme CODE 0 STDOUT "scheme recovered" DEPENDS coefficients.metric
  ARGS coefficients coeff-cube-l2d.vtu --dimensions 3 4 5 --scheme recovered -o coeff-r.vti)
mf_cli_test(coefficients.cell-metric CODE 0
  STDOUT "scheme piecewise-constant, cell metric edge-lengths" DEPENDS coefficients.metric
  ARGS coefficients coeff-cube-l2d.vtu --depth 1 --scheme piecewise-constant
       --cell-metric edge-lengths -o coeff-pc.vti)
mf_cli_test(coefficients.bad-cell-metric CODE 2
  STDERR "--cell-metric: unknown cell metric 'regge' \\(expected mean or edge-lengths\\)"
  DEPENDS coefficients.metric
  ARGS coefficients coeff-cube-l2d.vtu --depth 1 --scheme piecewise-constant --cell-metric regge
       -o x.vti)
mf_cli_test(coefficients.cell-metric-needs-scheme CODE 2
  STDERR "--cell-metric applies to --scheme piecewise-constant only" DEPENDS coefficients.metric
  ARGS coefficients coeff-cube-l2d.vtu --depth 1 --cell-metric edge-lengths -o x.vti)
mf_cli_test(run.adaptive-cell-metric CODE 0 STDOUT "adaptive"
  ARGS run --box 0 0 0 1 1 1 --max-volume 0.01 --preset layers2d --adaptive --depth 2
       --scheme piecewise-constant --cell-metric edge-lengths -o run-adaptive-pc)
mf_cli_test(run.adaptive-cell-metric-needs-scheme CODE 2
  STDERR "--cell-metric applies to --scheme piecewise-constant only"
  ARGS run --box 0 0 0 1 1 1 --preset layers2d --adaptive --depth 2 --cell-metric edge-lengths
       -o x)
mf_cli_test(coefficients.no-metric CODE 1 STDERR "missing point array 'MetricSqrt'"
  DEPENDS coefficients.mesh ARGS coefficients coeff-cube.vtu --depth 1 -o x.vti)
mf_cli_test(coefficients.voxel-size CODE 0 STDOUT "coefficients: 5 x 5 x 5 voxels, 125 inside"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --voxel-size 0.2 -o coeff-h.vti)
mf_cli_test(coefficients.voxel-size-and-depth CODE 2 STDERR "--voxel-size .* does not go with --depth"
  DEPENDS coefficients.metric
  ARGS coefficients coeff-cube-l2d.vtu --voxel-size 0.2 --depth 2 -o x.vti)
mf_cli_test(coefficients.stretched-and-dimensions CODE 2 STDERR "--dimensions .* does not go with"
  DEPENDS coefficients.metric
  ARGS coefficients coeff-cube-l2d.vtu --stretched --dimensions 2 2 2 -o x.vti)
mf_cli_test(coefficients.bad-voxel-size CODE 2 STDERR "--voxel-size must be finite and > 0"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --voxel-size -1 -o x.vti)
mf_cli_test(coefficients.bad-depth CODE 2 STDERR "--depth must be between 0 and 10"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --depth 12 -o x.vti)
mf_cli_test(coefficients.bad-scheme CODE 2 STDERR "unknown connection scheme 'fancy'"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --scheme fancy -o x.vti)
mf_cli_test(coefficients.bad-eps CODE 2 STDERR "--eps must be finite and > 0"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --eps -1 -o x.vti)
mf_cli_test(transport.missing-segments CODE 1 STDERR "cannot open 'nonexistent.txt'"
  DEPENDS coefficients.metric ARGS transport coeff-cube-l2d.vtu --segments nonexistent.txt -o r.txt)
mf_cli_test(transport.bad-eps CODE 2 STDERR "--eps must be finite and > 0"
  DEPENDS coefficients.metric ARGS transport coeff-cube-l2d.vtu --segments x.txt --eps 0 -o r.txt)

# frames / singularities / run (values are checked in Testing/Cxx/Filters/TestFrameField)
mf_cli_test(frames.help CODE 0 STDOUT "--steps" ARGS frames --help)
mf_cli_test(singularities.help CODE 0 STDOUT "SING.vtp" ARGS singularities --help)
mf_cli_test(run.help CODE 0 STDOUT "--preset" ARGS run --help)
mf_cli_test(run.box CODE 0
  STDOUT "run: 512 voxels \\(512 inside\\), [0-9]+ iterations, final energy [-0-9.e+]+, [0-9]+ singular curves .*, total length [0-9.]+ \\(staircase [0-9.]+\\), wall [0-9.]+ s"
  ARGS run --box 0 0 0 1 1 1 --preset layers2d --k 10 --depth 2 -o run-l2d)
mf_cli_test(frames.coefficients CODE 0 STDOUT "frames: 8 x 8 x 8 voxels \\(512 inside\\)"
  DEPENDS run.box ARGS frames run-l2d/coefficients.vti --mesh run-l2d/mesh.vtu -o frames-l2d.vti)
mf_cli_test(frames.mesh CODE 0 STDOUT "frames: 4 x 4 x 4 voxels"
  DEPENDS run.box ARGS frames run-l2d/mesh.vtu --depth 1 --steps 10 -o frames-d1.vti)
mf_cli_test(singularities.frames CODE 0 STDOUT "singularities: [0-9]+ singular curves"
  DEPENDS frames.coefficients
  ARGS singularities frames-l2d.vti --coefficients run-l2d/coefficients.vti -o sing-l2d.vtp)
# frames.vti does not repeat the coefficients: without them the curves would be a flat grid's.
mf_cli_test(singularities.no-transports CODE 1 STDERR "has no transports.*--coefficients COEFFS.vti"
  DEPENDS frames.coefficients ARGS singularities frames-l2d.vti -o x.vtp)
mf_cli_test(coefficients.run-depth1 CODE 0 STDOUT "coefficients: 4 x 4 x 4 voxels"
  DEPENDS run.box ARGS coefficients run-l2d/mesh.vtu --depth 1 -o coeff-run-d1.vti)
mf_cli_test(singularities.other-grid CODE 1 STDERR "the coefficients image \\(input 1\\) is not the frames' voxel grid: 4 x 4 x 4"
  DEPENDS frames.coefficients coefficients.run-depth1
  ARGS singularities frames-l2d.vti --coefficients coeff-run-d1.vti -o x.vtp)
mf_cli_test(coefficients.depth2 CODE 0 STDOUT "coefficients: 8 x 8 x 8 voxels"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --depth 2 -o coeff-d2.vti)
mf_cli_test(singularities.other-mesh CODE 1 STDERR "coeff-d2.vti' was computed from another mesh"
  DEPENDS frames.coefficients coefficients.depth2
  ARGS singularities frames-l2d.vti --coefficients coeff-d2.vti -o x.vtp)
mf_cli_test(frames.all-arrays CODE 0 STDOUT "frames: 8 x 8 x 8 voxels"
  DEPENDS run.box ARGS frames run-l2d/coefficients.vti --all-arrays --steps 5 -o frames-all.vti)
mf_cli_test(singularities.all-arrays CODE 0 STDOUT "singularities: [0-9]+ singular curves"
  DEPENDS frames.all-arrays ARGS singularities frames-all.vti -o sing-all.vtp)
mf_cli_test(frames.depth-for-image CODE 2 STDERR "--depth and --scheme apply to a mesh input"
  DEPENDS run.box ARGS frames run-l2d/coefficients.vti --depth 3 -o x.vti)
mf_cli_test(frames.too-deep CODE 1 STDERR "refused before allocating"
  DEPENDS run.box ARGS frames run-l2d/mesh.vtu --depth 9 -o x.vti)
mf_cli_test(frames.no-metric CODE 1 STDERR "rotation coefficients failed"
  DEPENDS coefficients.mesh ARGS frames coeff-cube.vtu --depth 1 -o x.vti)
mf_cli_test(frames.bad-steps CODE 2 STDERR "--steps must be between 1 and 1000000"
  DEPENDS run.box ARGS frames run-l2d/coefficients.vti --steps 0 -o x.vti)
mf_cli_test(singularities.not-frames CODE 1 STDERR "no point array 'Rotation'"
  DEPENDS run.box ARGS singularities run-l2d/coefficients.vti -o x.vtp)
mf_cli_test(run.no-intermediates CODE 0 STDOUT "run: 64 voxels"
  EXISTS run-noint/mesh.vtu run-noint/frames.vti run-noint/singularities.vtp
  ABSENT run-noint/coefficients.vti
  ARGS run --box 0 0 0 1 1 1 --max-volume 0.01 --preset layers2d --depth 1 --no-intermediates
    -o run-noint)
mf_cli_test(run.no-intermediates-singularities CODE 0 STDOUT "singularities: [0-9]+ singular curves"
  DEPENDS run.no-intermediates ARGS singularities run-noint/frames.vti -o run-noint-curves.vtp)
mf_cli_test(run.no-depth CODE 2 STDERR "--depth D is required"
  ARGS run --box 0 0 0 1 1 1 --preset constant -o x)
# The real voxel count: cubic voxels on a 1 x 0.5 x 0.25 box (the 64^3 of before with --stretched).
mf_cli_test(run.dry-run-cubic CODE 0 STDOUT "depth 5: 64 x 32 x 16 = 32768 voxels"
  ARGS run --box 0 0 0 1 0.5 0.25 --preset constant --depth 5 --dry-run)
mf_cli_test(run.dry-run-stretched CODE 0 STDOUT "depth 5: 64 x 64 x 64 = 262144 voxels"
  ARGS run --box 0 0 0 1 0.5 0.25 --preset constant --depth 5 --stretched --dry-run)
mf_cli_test(run.max-memory-cubic CODE 1 STDERR "the grid 256 x 128 x 64 = 2097152 voxels needs about"
  ARGS run --box 0 0 0 1 0.5 0.25 --preset constant --depth 7 --max-memory 100 --dry-run)
mf_cli_test(run.bad-preset CODE 2 STDERR "preset"
  ARGS run --box 0 0 0 1 1 1 --preset wavy --depth 1 -o x)

# export: the run's frames onto its tets (.fra + .mesh + .perm), then bad inputs.
mf_cli_test(export.run CODE 0 STDOUT "export: [0-9]+ tet frames -> run-l2d.fra \\(\\+ run-l2d.mesh, run-l2d.perm with"
  DEPENDS run.box ARGS export run-l2d/frames.vti run-l2d/mesh.vtu --perm -o run-l2d.fra)
mf_cli_test(export.not-frames CODE 1 STDERR "has no 9-component point array 'SH'"
  DEPENDS run.box ARGS export run-l2d/coefficients.vti run-l2d/mesh.vtu -o x.fra)
# Frames made in a metric, exported onto the same tets without it: refused (the .fra would hold
# the frames of A = I), nothing written.
mf_cli_test(run.ball-radial CODE 0 STDOUT "run: [0-9]+ voxels"
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset radial --depth 2 -o run-ball-radial)
mf_cli_test(export.mesh-without-metric CODE 1
  STDERR "'run-ball-radial/frames.vti' was computed with a metric, but '.*sphere_r0.17.mesh' has no MetricSqrt: its tets would get the frames of A = I"
  DEPENDS run.ball-radial ABSENT ball-radial.fra ball-radial.mesh
  ARGS export run-ball-radial/frames.vti ${MF_DATA}/sphere_r0.17.mesh -o ball-radial.fra)
mf_cli_test(export.mesh-with-metric CODE 0 STDOUT "export: [0-9]+ tet frames -> ball-radial-ok.fra"
  DEPENDS run.ball-radial EXISTS ball-radial-ok.fra ball-radial-ok.mesh
  ARGS export run-ball-radial/frames.vti run-ball-radial/mesh.vtu -o ball-radial-ok.fra)
# Frames made with A = I everywhere (the constant preset) are exact on the tets without a
# MetricSqrt: the .mesh file they were computed on is taken, without the A = I warning.
mf_cli_test(run.ball-constant CODE 0 STDOUT "run: [0-9]+ voxels"
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --depth 2 -o run-ball-constant)
mf_cli_test(export.identity-metric-without-metric CODE 0
  STDOUT "export: [0-9]+ tet frames -> ball-constant.fra" STDERR "^$"
  DEPENDS run.ball-constant EXISTS ball-constant.fra ball-constant.mesh
  ARGS export run-ball-constant/frames.vti ${MF_DATA}/sphere_r0.17.mesh -o ball-constant.fra)
# Boundary tets are snapped onto the boundary by default, with the features of the frames' own
# FeatureAngle; --sampled-boundary keeps the samples (the values: testFrameExport); the feature
# angle is checked before anything is read.
mf_cli_test(export.snapped-boundary CODE 0 STDOUT "; boundary snapped, feature angle 45\\)"
  DEPENDS run.box ARGS export run-l2d/frames.vti run-l2d/mesh.vtu -o run-l2d-snapped.fra)
mf_cli_test(frames.feature-angle-30 CODE 0 EXISTS frames-fa30.vti
  DEPENDS run.box ARGS frames run-l2d/coefficients.vti --mesh run-l2d/mesh.vtu --feature-angle 30
    --steps 5 -o frames-fa30.vti)
mf_cli_test(export.feature-angle-of-the-frames CODE 0 STDOUT "; boundary snapped, feature angle 30\\)"
  DEPENDS frames.feature-angle-30 ARGS export frames-fa30.vti run-l2d/mesh.vtu -o fa30.fra)
mf_cli_test(export.sampled-boundary CODE 0 STDOUT "; boundary as sampled\\)"
  DEPENDS run.box ARGS export run-l2d/frames.vti run-l2d/mesh.vtu --sampled-boundary
    -o run-l2d-sampled.fra)
mf_cli_test(export.bad-feature-angle CODE 2
  STDERR "--feature-angle must be in \\[1, 89\\] degrees, got 90" ABSENT x.fra
  ARGS export no-such-frames.vti no-such-mesh.vtu --feature-angle 90 -o x.fra)
mf_cli_test(export.feature-angle-with-sampled-boundary CODE 2
  STDERR "--sampled-boundary snaps none" ABSENT x.fra
  ARGS export no-such-frames.vti no-such-mesh.vtu --feature-angle 30 --sampled-boundary -o x.fra)
# --rounding-width: the frames record it and export classifies the tets' roundings with it.
mf_cli_test(frames.rounding-width CODE 0 EXISTS frames-rw.vti
  DEPENDS run.box ARGS frames run-l2d/coefficients.vti --mesh run-l2d/mesh.vtu --rounding-width 0.2
    --steps 5 -o frames-rw.vti)
mf_cli_test(export.rounding-width-of-the-frames CODE 0
  STDOUT ". boundary snapped, feature angle 45, rounding width 0.2\\)"
  DEPENDS frames.rounding-width ARGS export frames-rw.vti run-l2d/mesh.vtu -o rw.fra)
mf_cli_test(export.rounding-width-given CODE 0 STDOUT ". boundary snapped, feature angle 45\\)"
  DEPENDS frames.rounding-width ARGS export frames-rw.vti run-l2d/mesh.vtu --rounding-width 0
    -o rw0.fra)
mf_cli_test(frames.bad-rounding-width CODE 2
  STDERR "--rounding-width must be a finite length >= 0, got -1" ABSENT x.vti
  ARGS frames no-such-coefficients.vti --rounding-width -1 -o x.vti)
mf_cli_test(export.rounding-width-with-sampled-boundary CODE 2
  STDERR "--rounding-width classifies the features the boundary tets are snapped to. --sampled-boundary snaps none"
  ABSENT x.fra
  ARGS export no-such-frames.vti no-such-mesh.vtu --rounding-width 0.1 --sampled-boundary -o x.fra)
mf_cli_test(run.adaptive-rounding-width CODE 2
  STDERR "--rounding-width applies to the uniform grid only. --adaptive does not use it"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --rounding-width 0.1
    -o x)
mf_cli_test(export.wrong-extension CODE 2 STDERR "the output must be a .fra file"
  DEPENDS run.box ARGS export run-l2d/frames.vti run-l2d/mesh.vtu -o x.txt)
# -o naming a directory is refused before the work, by every command writing a file (main());
# export also refuses a directory OUT.mesh, whose rename would fail after OUT.fra's.
add_test(NAME cli.output-directories COMMAND "${CMAKE_COMMAND}" -E make_directory
  "${MF_CLI_WORK}/dir-out.vti" "${MF_CLI_WORK}/dir-out.fra" "${MF_CLI_WORK}/dir-export.mesh")
set_tests_properties(cli.output-directories PROPERTIES LABELS "cli")
mf_cli_test(coefficients.output-is-a-directory CODE 1
  STDERR "the output 'dir-out.vti' is a directory. -o names the file to write"
  DEPENDS coefficients.metric output-directories
  ARGS coefficients coeff-cube-l2d.vtu --depth 1 -o dir-out.vti)
mf_cli_test(export.output-is-a-directory CODE 1
  STDERR "the output 'dir-out.fra' is a directory. -o names the file to write"
  DEPENDS run.box output-directories ABSENT dir-out.mesh
  ARGS export run-l2d/frames.vti run-l2d/mesh.vtu -o dir-out.fra)
mf_cli_test(export.mesh-is-a-directory CODE 1
  STDERR "the output 'dir-export.mesh' is a directory. export writes OUT.mesh and OUT.perm beside OUT.fra"
  DEPENDS run.box output-directories ABSENT dir-export.fra
  ARGS export run-l2d/frames.vti run-l2d/mesh.vtu -o dir-export.fra)

# singularities of the exported per-tet field (values: Testing/Cxx/Filters/TestTetSingularities),
# with the .perm and with the matchings recomputed from the .fra, then bad inputs.
mf_cli_test(singularities.tets-perm CODE 0 STDOUT "singularities: [0-9]+ singular curves .* -> run-l2d-tets.vtp"
  DEPENDS export.run ARGS singularities run-l2d.mesh --fra run-l2d.fra --perm run-l2d.perm -o run-l2d-tets.vtp)
mf_cli_test(singularities.tets-fra CODE 0 STDOUT "singularities: [0-9]+ singular curves"
  DEPENDS export.run ARGS singularities run-l2d.mesh --fra run-l2d.fra -o run-l2d-tets-fra.vtp)
mf_cli_test(singularities.tets-no-fra CODE 2 STDERR "a tet mesh needs its frames: --fra"
  DEPENDS export.run ARGS singularities run-l2d.mesh -o x.vtp)
mf_cli_test(singularities.tets-wrong-count CODE 1 STDERR "run-l2d.fra has [0-9]+ frames for the 2974 cells"
  DEPENDS export.run ARGS singularities ${MF_DATA}/cubeS.mesh --fra run-l2d.fra -o x.vtp)
mf_cli_test(singularities.tets-wrong-perm CODE 1 STDERR "run-thesis.perm is for [0-9]+ tets, run-l2d.mesh has [0-9]+"
  DEPENDS export.run export.thesis-scheme
  ARGS singularities run-l2d.mesh --fra run-l2d.fra --perm run-thesis.perm -o x.vtp)
mf_cli_test(singularities.fra-with-image CODE 2 STDERR "--fra and --perm go with a tet mesh"
  DEPENDS run.box ARGS singularities run-l2d/frames.vti --fra run-l2d.fra -o x.vtp)

# One set of defaults: the stage commands take run's connection scheme (the frames arrays of the
# stage-by-stage commands and of run are compared in Testing/Cxx/Filters/TestStagesMatchRun), and
# export matches faces with the connection the frames were made with.
mf_cli_test(coefficients.default-scheme CODE 0 STDOUT "scheme recovered, eps 1e-06"
  DEPENDS coefficients.metric ARGS coefficients coeff-cube-l2d.vtu --depth 1 -o coeff-default.vti)
mf_cli_test(connection.default-scheme CODE 0 STDOUT "connection: scheme recovered"
  DEPENDS coefficients.metric ARGS connection coeff-cube-l2d.vtu -o conn-default.vtu)
mf_cli_test(help.default-scheme CODE 0 STDOUT "--scheme NAME +connection thesis, recovered, centroid or piecewise-constant \\(default recovered"
  ARGS transport --help)
mf_cli_test(export.run-scheme CODE 0 STDOUT "face matchings \\(connection recovered\\)"
  DEPENDS run.box ARGS export run-l2d/frames.vti run-l2d/mesh.vtu --perm -o run-l2d-scheme.fra)
mf_cli_test(run.thesis CODE 0 STDOUT "run: 64 voxels"
  ARGS run --box 0 0 0 1 1 1 --max-volume 0.01 --preset layers2d --depth 1 --scheme thesis -o run-thesis)
mf_cli_test(export.thesis-scheme CODE 0 STDOUT "face matchings \\(connection thesis\\)"
  DEPENDS run.thesis ARGS export run-thesis/frames.vti run-thesis/mesh.vtu --perm -o run-thesis.fra)

# Data safety (Python, standard library only): full disks leave old files intact, outputs never
# replace inputs.
find_program(MF_CLI_PYTHON NAMES python3)
if(MF_CLI_PYTHON)
  add_test(NAME cli.data-safety
    COMMAND "${MF_CLI_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/TestDataSafety.py" -v)
  set_tests_properties(cli.data-safety PROPERTIES LABELS "cli" TIMEOUT 300
    ENVIRONMENT "METRICFIELDS=$<TARGET_FILE:metricfields>;MF_DATA=${MF_DATA};MF_WORK=${MF_CLI_WORK}")
endif()
if(MF_CLI_PYTHON)
  # run killed at random moments (SIGINT, SIGTERM): the folder always holds one complete run.
  add_test(NAME cli.run-folder-faults
    COMMAND "${MF_CLI_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/TestRunFolderFaults.py" -v)
  set_tests_properties(cli.run-folder-faults PROPERTIES LABELS "cli" TIMEOUT 300
    ENVIRONMENT "METRICFIELDS=$<TARGET_FILE:metricfields>;MF_DATA=${MF_DATA};MF_WORK=${MF_CLI_WORK}")
  # verify: a run folder against its manifest (tampered, missing, extra, mixed files).
  add_test(NAME cli.verify
    COMMAND "${MF_CLI_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/TestRunFolderVerify.py" -v)
  set_tests_properties(cli.verify PROPERTIES LABELS "cli" TIMEOUT 300
    ENVIRONMENT "METRICFIELDS=$<TARGET_FILE:metricfields>;MF_WORK=${MF_CLI_WORK}")
endif()

# metric design (regexes avoid ';', the CMake list separator, which would cut them short; values
# are checked in Testing/Cxx/Core/testMetricDesign and the ParaView test)
set(MF_CLI_CSV "${CMAKE_CURRENT_SOURCE_DIR}/data")
mf_cli_test(metric.design CODE 0
  STDOUT "harmonic design, boundary size 0.1, interior size 0.4 on 790 points. eigenvalues of A in \\[4.31[0-9]*, 10\\]. 352 constrained vertices. integrated curvature [0-9.]+ -> design.vtu"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --boundary-size 0.1 --interior-size 0.4 --curvature
       -o design.vtu)
# Harmonic: A stays within the two constraints' [5, 20] (maximum principle); low-curvature
# overshoots it (measured [4.46, 26.5]).
mf_cli_test(metric.design-csv CODE 0
  STDOUT "harmonic design, 2 constraint points on 790 points. eigenvalues of A in \\[5, 20\\]. 2 constrained"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --constraints ${MF_CLI_CSV}/constraints.csv
       -o design-csv.vtu)
mf_cli_test(metric.design-csv-low-curvature CODE 0
  STDOUT "low-curvature design, 2 constraint points on 790 points. eigenvalues of A in \\[4.4[0-9]*, 26.5[0-9]*\\]"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --design low-curvature
       --constraints ${MF_CLI_CSV}/constraints.csv -o design-csv-lc.vtu)
mf_cli_test(metric.design-region CODE 0 STDOUT "region 1 \\(352 vertices\\) size 0.1"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --region-size 1 0.1 --interior-size 0.5
       -o design-region.vtu)
mf_cli_test(metric.design-region-missing CODE 1
  STDERR "has no boundary triangle with reference 7 \\(references: 1\\)"
  ABSENT design-region7.vtu
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --region-size 7 0.1 -o design-region7.vtu)
mf_cli_test(metric.design-bad-csv CODE 1 STDERR "constraints-bad.csv line 3: 5 numbers. expected"
  ABSENT design-bad.vtu
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --constraints ${MF_CLI_CSV}/constraints-bad.csv
       -o design-bad.vtu)
mf_cli_test(metric.design-with-preset CODE 2 STDERR "--preset does not combine with metric design"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --preset constant --boundary-size 0.1 -o x.vtu)
mf_cli_test(metric.design-nothing CODE 1 STDERR "no constraint and no interior size"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --design harmonic -o x.vtu)
mf_cli_test(metric.design-bad-mode CODE 2 STDERR "unknown metric design 'smooth'"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --design smooth --boundary-size 0.1 -o x.vtu)
mf_cli_test(metric.design-bad-size CODE 1 STDERR "BoundarySize must be finite and >= 0"
  ARGS metric ${MF_DATA}/sphere_r0.17.mesh --boundary-size -1 -o x.vtu)
mf_cli_test(metric.curvature-preset CODE 0 STDOUT "preset layers2d .*integrated curvature"
  ARGS metric ${MF_DATA}/cubeS.mesh --preset layers2d --curvature -o curvature-l2d.vtu)

# run --adaptive (values are checked in Testing/Cxx/Filters/TestAdaptiveFrameField): the octree's
# files, the .fra export of its resampled frames, bad options.
mf_cli_test(run.adaptive CODE 0
  STDOUT "run --adaptive: [0-9]+ leaves \\([0-9]+ inside\\), [0-9]+ iterations, final energy [-0-9.e+]+, 20 singular curves \\(20 valence 3.*8 junctions, 8 boundary ends, 0 interior ends"
  EXISTS run-adaptive/mesh.vtu run-adaptive/leaves.vtu run-adaptive/frames.vti
    run-adaptive/singularities.vtp
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --adaptive --depth 4
    --interior-depth 2 -o run-adaptive)
mf_cli_test(run.adaptive-holonomy-threshold CODE 2
  STDERR "--holonomy-threshold must be in \\[0, 3.2\\] radians, got -1"
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --adaptive --depth 3
    --holonomy-depth 3 --holonomy-threshold -1 -o run-adaptive-bad)
mf_cli_test(export.adaptive CODE 0 STDOUT "export: [0-9]+ tet frames -> run-adaptive.fra"
  DEPENDS run.adaptive ARGS export run-adaptive/frames.vti run-adaptive/mesh.vtu
    -o run-adaptive.fra)
# The resampled frames name their connection, so that export matches the faces with it.
mf_cli_test(run.adaptive-thesis CODE 0 STDOUT "run --adaptive: "
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset radial --adaptive --depth 3 --scheme thesis
    -o run-adaptive-thesis)
mf_cli_test(export.adaptive-thesis CODE 0 STDOUT "perm with [0-9]+ non-identity face matchings \\(connection thesis\\)"
  DEPENDS run.adaptive-thesis ARGS export run-adaptive-thesis/frames.vti
    run-adaptive-thesis/mesh.vtu --perm -o run-adaptive-thesis.fra)
mf_cli_test(singularities.adaptive-frames CODE 1
  STDERR "is the frames of run --adaptive resampled to a uniform grid"
  DEPENDS run.adaptive ARGS singularities run-adaptive/frames.vti -o run-adaptive-curves.vtp)
mf_cli_test(run.adaptive-bad-depth CODE 2 STDERR "--boundary-depth must be -1 \\(off\\) or between 0 and --depth 3"
  ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --boundary-depth 5 -o x)
mf_cli_test(run.adaptive-no-depth CODE 2 STDERR "--depth D is required with --adaptive"
  ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive -o x)
# run --adaptive counts the octree on its coarse levels before allocating the fine ones:
# --dry-run prints the estimate, and a tree over the memory limit is refused with nothing written.
mf_cli_test(run.adaptive-dry-run CODE 0
  STDOUT "run --adaptive --dry-run: depth 3: an estimated 4096 leaves, 4096 resampled voxels, estimated peak memory [0-9]+ MiB"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --dry-run -o x)
mf_cli_test(run.adaptive-dry-run-ball CODE 0
  STDOUT "depth 5: an estimated 52781 leaves, 262144 resampled voxels"
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --adaptive --depth 5 --dry-run)
mf_cli_test(run.adaptive-dry-run-two-passes CODE 0
  STDOUT "leaves without the singular criterion's band \\(known after the first pass. checked again then\\), [0-9]+ in the first pass"
  ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --adaptive --depth 5
    --singular-depth 5 --dry-run)
mf_cli_test(run.adaptive-too-large CODE 1
  STDERR "the octree of --adaptive --depth 12 has an estimated 549755813888 leaves and needs about [0-9]+ MiB, more than the limit of [0-9]+ MiB \\(3/4 of the RAM. --max-memory sets it\\)"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 12
    --interior-depth 12 -o x)
mf_cli_test(run.adaptive-max-memory CODE 1
  STDERR "the octree of --adaptive --depth 5 has an estimated 52781 leaves and needs about [0-9]+ MiB, more than --max-memory 10 MiB"
  ABSENT x ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --adaptive --depth 5
    --max-memory 10 -o x)
mf_cli_test(run.adaptive-bad-max-memory CODE 2 STDERR "--max-memory must be in \\[0, 1e12\\]"
  ABSENT x ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --adaptive --depth 5
    --max-memory -3 -o x)
mf_cli_test(frames.wrong-input-type CODE 1
  STDERR "'x.vtp' is neither a coefficients image \\(.vti\\) nor a tet mesh \\(.vtu, .vtk or .mesh\\)"
  ARGS frames x.vtp -o x.vti)
# An option of the other pipeline is refused, not ignored (the run would silently differ from
# its command line).
mf_cli_test(run.adaptive-uniform-option CODE 2
  STDERR "--feature-angle applies to the uniform grid only. --adaptive does not use it"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --feature-angle 30
    -o x)
# --max-normal-blend applies to both pipelines (the same rule for voxels and leaves).
mf_cli_test(run.adaptive-max-normal-blend CODE 0 STDOUT "run --adaptive: "
  ARGS run --box 0 0 0 1 1 1 --max-volume 0.01 --preset constant --adaptive --depth 2
    --max-normal-blend 0 -o run-adaptive-blend)
mf_cli_test(run.adaptive-bad-max-normal-blend CODE 2
  STDERR "--max-normal-blend must be in \\[0, 90\\] degrees, got 91"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3
    --max-normal-blend 91 -o x)
mf_cli_test(run.adaptive-single-precision CODE 2 STDERR "--single-precision applies to the uniform"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --single-precision
    -o x)
mf_cli_test(run.mesh-with-tetgen-option CODE 2
  STDERR "--max-volume applies to --box or a surface \\(TetGen\\). the tet mesh '.*sphere_r0.17.mesh' is used as it is"
  ABSENT x ARGS run ${MF_DATA}/sphere_r0.17.mesh --preset constant --depth 2 --max-volume 0.01
    -o x)
mf_cli_test(run.adaptive-double-precision CODE 2 STDERR "--double-precision applies to the uniform"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --double-precision
    -o x)
# --steps is the one frames option the octree takes, parsed as for `frames`.
mf_cli_test(run.adaptive-steps CODE 0 STDOUT "run --adaptive: 512 leaves \\(512 inside\\), 3 iterations,"
  ARGS run --box 0 0 0 1 1 1 --max-volume 0.01 --preset layers2d --adaptive --depth 2 --steps 3
    -o run-adaptive-steps)
mf_cli_test(run.adaptive-bad-steps CODE 2 STDERR "--steps must be between 1 and 1000000"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3 --steps 0 -o x)
# --boundary-voxels: the octree's boundary leaves are those with uncovered faces, there is no
# layer to choose.
mf_cli_test(run.adaptive-boundary-voxels CODE 2
  STDERR "--boundary-voxels applies to the uniform grid only. --adaptive does not use it"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --adaptive --depth 3
    --boundary-voxels neighbour -o x)
# Both precisions at once: refused (exit 2), nothing written.
mf_cli_test(run.both-precisions CODE 2 STDERR "give --double-precision or --single-precision, not both"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --depth 2 --double-precision
    --single-precision -o x)
# --k of the constant preset would change nothing: refused in `metric` and `run`.
mf_cli_test(metric.k-with-constant CODE 2
  STDERR "--k applies to the presets layers2d, layers-iso and radial. --preset constant \\(A = I\\) has no parameter"
  ABSENT k-constant.vtu ARGS metric ${MF_DATA}/sphere_r0.17.mesh --preset constant --k 10
    -o k-constant.vtu)
mf_cli_test(run.k-with-constant CODE 2 STDERR "--k applies to the presets layers2d"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --k 4 --depth 2 -o x)
mf_cli_test(run.adaptive-k-with-constant CODE 2 STDERR "--preset constant \\(A = I\\) has no parameter"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --k 4 --adaptive --depth 3 -o x)
mf_cli_test(run.octree-option-without-adaptive CODE 2
  STDERR "--boundary-depth applies to the octree only: add --adaptive"
  ABSENT x ARGS run --box 0 0 0 1 1 1 --preset constant --depth 2 --boundary-depth 2 -o x)
