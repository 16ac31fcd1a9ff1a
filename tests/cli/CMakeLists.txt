# Command-line tests: bad input gives exit status 2 and a message naming the key; nothing
# crashes (docs/outputs.md).
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
# Result folders of the tests.  A folder of its own (results/): build folders from before
# output folders had a manifest hold result folders that --force now refuses to touch.
set(out ${CMAKE_CURRENT_BINARY_DIR}/results)
function(hgmf_cli_test name status pattern)
  add_test(NAME cli.${name} COMMAND ${expect} ${status} ${pattern} -- $<TARGET_FILE:hgmf> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli")
endfunction()

hgmf_cli_test(help 0 "Subcommands:" --help)
hgmf_cli_test(check_help 0 "--set" check --help)
hgmf_cli_test(no_command 2 "subcommand" )
hgmf_cli_test(misspelt_command 2 "unknown subcommand 'chek'. did you mean 'check'" chek)
hgmf_cli_test(misspelt_command_after_flag 2 "did you mean 'sweep'" --version swep)
hgmf_cli_test(unknown_command 2 "unknown subcommand 'xyzzy' .`hgmf --help` lists them" xyzzy)
# check --quiet: nothing on standard output or error for a valid case, the error for a bad one.
add_test(NAME cli.check_quiet COMMAND sh -c "output=$($<TARGET_FILE:hgmf> check --quiet 2>&1) && test -z \"$output\"")
set_tests_properties(cli.check_quiet PROPERTIES LABELS cli)
hgmf_cli_test(check_quiet_error 2 "wrong_unit.toml:2: key 'sheet.thickness'" check --quiet ${cases}/wrong_unit.toml)
hgmf_cli_test(unknown_option 2 "--bogus" check --bogus)
hgmf_cli_test(show_default 0 "blank_diameter = \"125 mm\"" show-default)
hgmf_cli_test(show_default_quiet 0 "blank_diameter = \"125 mm\"" show-default --quiet)
# cases/default.toml is the built-in case as show-default writes it, every key with its help:
# a key added to the schema must be added there too.
add_test(NAME cli.default_case_file_is_show_default
         COMMAND sh -c "$<TARGET_FILE:hgmf> show-default --quiet | diff - ${PROJECT_SOURCE_DIR}/cases/default.toml")
set_tests_properties(cli.default_case_file_is_show_default PROPERTIES LABELS cli)
hgmf_cli_test(check_default 0 "temperature = \"250 degC\"" check)
hgmf_cli_test(check_valid 0 "max_stroke = \"0.05 m\"" check ${cases}/valid.toml)
hgmf_cli_test(unknown_key 2 "unknown_key.toml:3: key 'sheet.blank_diamter': unknown key. did you mean 'sheet.blank_diameter'" check ${cases}/unknown_key.toml)
hgmf_cli_test(wrong_unit 2 "wrong_unit.toml:2: key 'sheet.thickness': .*wrong unit.*. expected a quantity in m" check ${cases}/wrong_unit.toml)
# What was expected is said once (the reader's "expected ..."), not once more by the parser.
hgmf_cli_test(wrong_unit_said_once 2 "key 'sheet.thickness': \"1 kg\" has the wrong unit .its dimension is kg.. expected a quantity in m such as \"1.0 mm\", in .5e-05, 0.01. m$" check ${cases}/wrong_unit.toml)
hgmf_cli_test(section_typo 2 "section_typo.toml:1: key 'shet': unknown section .shet.. did you mean '.sheet.'" check ${cases}/section_typo.toml)
hgmf_cli_test(unit_without_space 0 "thickness = \"0.0012 m\"" check --set sheet.thickness=1.2mm)
hgmf_cli_test(missing_unit 2 "key 'sheet.thickness': 1 has no unit" check ${cases}/missing_unit.toml)
hgmf_cli_test(negative_thickness 2 "key 'sheet.thickness': \"-1 mm\" is out of range. expected .*in .5e-05, 0.01. m" check ${cases}/negative_thickness.toml)
hgmf_cli_test(string_for_number 2 "key 'flc.imperfection': .*expected a plain number" check ${cases}/string_for_number.toml)
hgmf_cli_test(truncated 2 "truncated.toml:[0-9]+: not valid TOML" check ${cases}/truncated.toml)
hgmf_cli_test(binary 2 "binary.toml: (is a binary file|.*not valid TOML)" check ${cases}/binary.toml)
hgmf_cli_test(missing_file 2 "does not exist" check ${cases}/no_such_file.toml)
hgmf_cli_test(folder_as_case 2 "is a folder" check ${cases})
hgmf_cli_test(set_wrong_unit 2 "--set: key 'process.temperature': .*wrong unit" check --set "process.temperature=250 mm")
hgmf_cli_test(set_unknown_key 2 "--set: key 'process.temp': unknown key" check --set "process.temp=250 degC")
hgmf_cli_test(set_value 0 "temperature = \"300 degC\"" check --set "process.temperature=300 degC")
hgmf_cli_test(small_blank 2 "key 'sheet.blank_diameter': a blank of 70 mm does not reach the die face" check --set "sheet.blank_diameter=70 mm")
hgmf_cli_test(thin_gap 2 "key 'tools.holder_gap_ratio'" check --set tools.holder_gap_ratio=0.95)
# Values that parse but make no sense at the process temperature are named when read.
hgmf_cli_test(youngs_modulus_extrapolated 2 "--set: key 'sheet.youngs_modulus_300C': E is linear .* must be > 0" check --set "sheet.youngs_modulus_300C=10 GPa" --set "process.temperature=400 degC")
hgmf_cli_test(non_convex_hill 2 "key 'sheet.r_intercept': r = .*Hill-48 needs r > -0.5" check --set "sheet.r_intercept=-0.9" --set sheet.yield_function=hill48)
# The yield function: its keys go through the schema (choice, range) and must describe a
# function that exists at the process temperature's r.
hgmf_cli_test(hosford_needs_positive_r 2 "key 'sheet.r_intercept': r = .*Hosford needs r > 0" check --set "sheet.r_intercept=-0.4" --set sheet.yield_function=hosford)
hgmf_cli_test(yield_function_unknown 2 "key 'sheet.yield_function': .vonmises. is not a choice. expected one of .hosford., .yld2000., .hill48." check --set sheet.yield_function=vonmises)
hgmf_cli_test(yield_exponent_out_of_range 2 "key 'sheet.yield_exponent': 1.5 is out of range. expected a plain number in .2, 16." check --set sheet.yield_exponent=1.5)
hgmf_cli_test(biaxial_yield_ratio_out_of_range 2 "key 'sheet.biaxial_yield_ratio': 3 is out of range" check --set sheet.biaxial_yield_ratio=3)
hgmf_cli_test(yld2000_unreachable 2 "key 'sheet.biaxial_yield_ratio': at 250 degC: no Yld2000-2d function" check --set sheet.yield_function=yld2000 --set sheet.biaxial_yield_ratio=0.5)
hgmf_cli_test(yield_function_set 0 "yield_function = .yld2000." check --set sheet.yield_function=yld2000 --set sheet.yield_exponent=6)
hgmf_cli_test(through_thickness_stress_unknown 2 "key .sheet.through_thickness_stress.: .plane. is not a choice. expected one of .face_pressures., .plane_stress." check --set sheet.through_thickness_stress=plane)
hgmf_cli_test(through_thickness_stress_set 0 "through_thickness_stress = .plane_stress." check --set sheet.through_thickness_stress=plane_stress)
hgmf_cli_test(path_ratio_below_minus_one 2 "key 'flc.path_ratio_min': -1.5 is out of range. expected a plain number in .-1, 1." check --set flc.path_ratio_min=-1.5)
hgmf_cli_test(fld_hill48_from_minus_one 0 "-1.000 .*no necking" fld --set sheet.yield_function=hill48 --set flc.path_ratios=5 --out ${CMAKE_CURRENT_BINARY_DIR}/fld_hill48 --force)
hgmf_cli_test(flow_law_without_yield 2 "key 'sheet.hardening_exponent': the flow law's initial yield strain eps0" check --set sheet.hardening_exponent=0.9999999999999999)
hgmf_cli_test(quantity_out_of_range 2 "key 'sheet.youngs_modulus_20C': .*out of range" check --set "sheet.youngs_modulus_20C=1e308 GPa")
hgmf_cli_test(number_out_of_range 2 "key 'flc.imperfection': .*out of range" check --set "flc.imperfection=1e400")

hgmf_cli_test(fld_writes_csv 0 "FLC .Marciniak-Kuczynski. at 250 degC" fld --out ${out}/fld --force)
hgmf_cli_test(fld_existing_out 2 "already holds the results of hgmf fld. give --force" fld --out ${out}/fld_twice --temperature 250)
set_tests_properties(cli.fld_existing_out PROPERTIES FIXTURES_REQUIRED fld_twice)
add_test(NAME cli.fld_first_run COMMAND $<TARGET_FILE:hgmf> fld --quiet --force --out ${out}/fld_twice)
set_tests_properties(cli.fld_first_run PROPERTIES FIXTURES_SETUP fld_twice LABELS cli)
hgmf_cli_test(fld_bad_temperature 2 "--temperature" fld --temperature hot --out ${out}/fld_bad)
hgmf_cli_test(fld_table_without_file 2 "flc.table" fld --set flc.method=table --out ${out}/fld_table)
hgmf_cli_test(fld_from_table 0 "FLC .table. at 250 degC" fld ${cases}/flc_table.toml --out ${out}/fld_from_table --force)
hgmf_cli_test(bulge_small 0 "pole height" bulge --set "bulge.max_pressure=3 MPa" --set "bulge.element_size=2 mm" --out ${out}/bulge --force)
hgmf_cli_test(bulge_tooling_small_blank 2 "sheet.blank_diameter" bulge --set bulge.setup=tooling --set "sheet.blank_diameter=85 mm" --out ${out}/bulge_bad)
hgmf_cli_test(report_not_a_folder 2 "is not a result folder" report ${cases}/valid.toml)

# Every case shipped in cases/ is valid (a smoke test of the examples).
file(GLOB shipped_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.toml)
foreach(case_file IN LISTS shipped_cases)
  get_filename_component(case_name ${case_file} NAME_WE)
  hgmf_cli_test(case_${case_name} 0 "hgmf case, resolved" check ${case_file})
endforeach()

# The DEM commands on small beds (the full-size runs are benchmarks).
set(small_compression --set compression.particles=150 --set compression.points=4
    --set compression.max_axial_strain=0.004 --set "compression.cylinder_diameter=4 mm")
hgmf_cli_test(compress_small 0 "compressed to axial strain 0.004" compress ${small_compression} --out ${out}/compress --force)
hgmf_cli_test(calibrate_small 0 "fitted kn = " calibrate ${small_compression} --set compression.calibrate_ks=false
              --set compression.calibration_search_steps=2 --set compression.calibration_rounds=1
              --measured ${cases}/measured_compression.csv --out ${out}/calibrate --force)
hgmf_cli_test(calibrate_needs_measured 2 "--measured" calibrate --out ${out}/calibrate_none)
# The round bed (bed.geometry = "sector", docs/dem.md "The round bed"): a small quadrant of
# spheres compressed; the sphere stiffnesses are required, a sector too narrow for its core
# is refused naming bed.sector_angle; calibrate fits the spheres' kn; pressure-test runs in
# a small quadrant (sensors.csv in the slice's columns, stages.csv with the ring's forces in N)
# and hgmf check gives its sphere count.
set(sphere_stiffness --set bed.geometry=sector --set "bed.sphere_normal_stiffness=1e5 N/m"
    --set "bed.sphere_shear_stiffness=4e4 N/m")
hgmf_cli_test(compress_sector_small 0 "compressed to axial strain 0.004" compress ${small_compression}
              ${sphere_stiffness} --set "compression.cylinder_diameter=2.5 mm" --set compression.layers=2
              --out ${out}/compress_sector --force)
# A sphere bed's bulk porosity (docs/dem.md, "The bulk porosity") under the bed's line.
hgmf_cli_test(compress_sector_bulk_porosity 0 "bulk porosity at an inset of n largest diameters from the walls, axis and top: 0: 0[.][0-9]+, 1: "
              compress ${small_compression} ${sphere_stiffness} --set "compression.cylinder_diameter=2.5 mm"
              --set compression.layers=2 --out ${out}/compress_sector_bulk --force)
hgmf_cli_test(check_sector_estimate 0 "sector bed .90 deg, axis closed by mirror planes.: about [0-9]+ spheres"
              check ${sphere_stiffness})
hgmf_cli_test(check_sector_pressure_test_estimate 0 "hgmf pressure-test: 300 spheres"
              check ${sphere_stiffness} --set pressure_test.particles=300)
hgmf_cli_test(pressure_test_sector_small 0 "force balance .the ring.: indenter [0-9.]+ N = bottom"
              pressure-test ${sphere_stiffness} --set pressure_test.particles=300
              --set "pressure_test.cylinder_diameter=3 mm" --set pressure_test.layers=2
              --set "pressure_test.loads=1 MPa" --set pressure_test.radial_sensors=3
              --set pressure_test.axial_sensors=3 --out ${out}/pressure_test_sector --force)
set_tests_properties(cli.pressure_test_sector_small PROPERTIES FIXTURES_SETUP pressure_test_sector_small)
add_test(NAME cli.pressure_test_sector_small_outputs COMMAND ${expect} 0 "sector sensors ok" -- bash -c
         "cd ${out}/pressure_test_sector && test \"$(head -1 sensors.csv)\" = load_MPa,sensor,kind,position_mm,pressure_MPa && test $(grep -c ',radial,' sensors.csv) = 3 && test $(grep -c ',axial,' sensors.csv) = 3 && head -1 stages.csv | grep -q indenter_force_N,bottom_force_N,wall_support_N && echo sector sensors ok")
set_tests_properties(cli.pressure_test_sector_small_outputs PROPERTIES FIXTURES_REQUIRED pressure_test_sector_small LABELS cli)
hgmf_cli_test(sector_needs_sphere_stiffness 2 "key 'bed.sphere_normal_stiffness': a sector bed"
              check --set bed.geometry=sector)
hgmf_cli_test(sector_too_narrow 0 "^# hgmf compress / calibrate refuses this case: --set: key 'bed.sector_angle': a sector of 2 deg is too narrow.*at least 9.327 deg"
              check ${sphere_stiffness} --set bed.sector_axis=core --set "bed.sector_angle=2 deg")
hgmf_cli_test(compress_sector_too_narrow 2 "key 'bed.sector_angle': a sector of 2 deg is too narrow.*at least 9.327 deg"
              compress ${sphere_stiffness} --set bed.sector_axis=core --set "bed.sector_angle=2 deg"
              --out ${out}/compress_sector_narrow --force)
hgmf_cli_test(sector_mirror_angle 2 "key 'bed.sector_angle': mirror planes close a sector of 90 or 180 deg only"
              check ${sphere_stiffness} --set "bed.sector_angle=60 deg")
hgmf_cli_test(calibrate_sector_small 0 "fitted kn = [0-9.e+]+ N/m, ks" calibrate ${small_compression}
              ${sphere_stiffness} --set "compression.cylinder_diameter=2.5 mm" --set compression.layers=2
              --set compression.calibrate_ks=false --set compression.calibration_search_steps=2
              --set compression.calibration_rounds=1 --measured ${cases}/measured_compression.csv
              --out ${out}/calibrate_sector --force)
# hgmf run with the round bed: a small quadrant of spheres (beads 15 times their size, about
# 5,600 spheres, filled by the under-compaction) forms the part; its summary and log say
# which bed ran and where it came from (the bed cache); spheres.pvd holds each stage's spheres with the
# quadrant's four copies round the axis.  Mirror planes at another angle than 90 deg are
# refused naming the key.
set(small_sector --set "bed.height=20 mm" --set bed.size_amplification=15 --set sheet.elements=50
    --set sheet.thickness_points=5 --set "process.target_forming_height=2 mm"
    --set "process.simulated_punch_speed=1 m/s" --set bed.geometry=sector
    --set "bed.sphere_normal_stiffness=1e6 N/m" --set "bed.sphere_shear_stiffness=4e5 N/m" --threads 1)
hgmf_cli_test(run_sector_small 0 "in the sphere sector section" run ${small_sector}
              --out ${out}/run_sector --force)
set_tests_properties(cli.run_sector_small PROPERTIES FIXTURES_SETUP run_sector_small)
add_test(NAME cli.run_sector_small_outputs COMMAND ${expect} 0 "sector outputs ok" -- bash -c
         "cd ${out}/run_sector && grep -q '\"bed_geometry\": \"sector\"' summary.json && grep -q 'porosity 0.[3-4][0-9]* by volume' run.log && grep -q 'bed: bulk porosity by volume at an inset' run.log && grep -q 'bed cache: key [0-9a-f]*, bed \\(generated\\|reused\\)' run.log && test -s sheet.csv && test -s history.csv && p=$(grep -o '\"particles\": [0-9]*' summary.json | grep -o '[0-9]*$') && grep -aq \"NumberOfPoints=.$((4 * p)).\" spheres/stage_1.vtp && grep -aq 'Name=.copy.' spheres/stage_0.vtp && grep -q 'spheres/stage_1.vtp' spheres.pvd && echo sector outputs ok")
set_tests_properties(cli.run_sector_small_outputs PROPERTIES FIXTURES_REQUIRED run_sector_small LABELS cli)
# --resume reads the sphere bed's checkpoint (bit for bit: tests/verification/coupling
# test_resume.cpp); a finished run has nothing to resume.
hgmf_cli_test(run_sector_resume_finished 0 "holds a finished run. nothing to resume"
              run ${small_sector} --out ${out}/run_sector --resume)
set_tests_properties(cli.run_sector_resume_finished PROPERTIES FIXTURES_REQUIRED run_sector_small)
hgmf_cli_test(run_sector_mirror_half 2 "key 'bed.sector_angle': hgmf run closes the axis by mirror planes for the quadrant only"
              run ${small_sector} --set "bed.sector_angle=180 deg" --out ${out}/run_sector_half --force)
hgmf_cli_test(check_sector_mirror_half 0 "^# hgmf run / sweep refuses this case: --set: key 'bed.sector_angle': hgmf run closes the axis by mirror planes for the quadrant only"
              check ${small_sector} --set "bed.sector_angle=180 deg")
hgmf_cli_test(calibrate_bad_measured 2 "bad_measured_compression.csv:3" calibrate --measured ${cases}/bad_measured_compression.csv --out ${out}/calibrate_bad)
hgmf_cli_test(pressure_test_small 0 "force balance" pressure-test --set pressure_test.particles=300
              --set "pressure_test.cylinder_diameter=6 mm" --set pressure_test.layers=3 --set "pressure_test.loads=1 MPa"
              --set pressure_test.radial_sensors=3 --set pressure_test.axial_sensors=3 --out ${out}/pressure_test --force)
hgmf_cli_test(pressure_test_bad_load 2 "pressure_test.loads" pressure-test --set "pressure_test.loads=1 MPa,-2 MPa" --out ${out}/pressure_bad)
hgmf_cli_test(fld_temperature_out_of_range 2 "--temperature.*out of range" fld --temperature 1000 --out ${out}/fld_hot)

# hgmf run: bad geometry is an input error (exit 2) naming the key, before any simulation.
hgmf_cli_test(run_small_blank 2 "key 'sheet.blank_diameter': a blank of 70 mm does not reach the die face" run --set "sheet.blank_diameter=70 mm" --out ${out}/run_bad --force)
hgmf_cli_test(run_thin_gap 2 "key 'tools.holder_gap_ratio'" run --set tools.holder_gap_ratio=0.95 --out ${out}/run_bad --force)
hgmf_cli_test(run_wide_gap 2 "key 'tools.holder_gap_ratio': the gap between sheet and holder" run --set tools.holder_gap_ratio=1.5 --out ${out}/run_bad --force)
hgmf_cli_test(run_low_bed 2 "key 'bed.height'" run --set "bed.height=1 mm" --out ${out}/run_bad --force)
hgmf_cli_test(run_huge_particles 2 "key 'bed.size_amplification': particles of 9.8 mm do not fit 5 across the half chamber" run --set bed.size_amplification=70 --set "bed.height=70 mm" --set "tools.cone_depth=75 mm" --out ${out}/run_bad --force)
hgmf_cli_test(run_wide_chamber 2 "key 'tools.chamber_diameter'" run --set "tools.chamber_diameter=130 mm" --out ${out}/run_bad --force)
hgmf_cli_test(run_deep_target 2 "key 'process.target_forming_height'" run --set "process.target_forming_height=80 mm" --out ${out}/run_bad --force)
hgmf_cli_test(run_help 0 "--resume" run --help)

# --to-fracture: the small coupled case with an FLC far below the sheet's tears within a
# few millimetres; the answer names H_max, the zone and the strain path, summary.json
# carries the limit, case.toml the limits --to-fracture set (the cone depth, the bed height).
set(small_bed --set "bed.height=20 mm" --set bed.size_amplification=5 --set sheet.elements=50
    --set sheet.thickness_points=5 --threads 1)
hgmf_cli_test(run_to_fracture 0 "limit: H_max = [0-9.]+ mm. it tears in the [a-z-]+ .initial radius [0-9.]+ mm. under [a-z ]+ .minor/major strain"
              run ${cases}/low_flc.toml ${small_bed} --to-fracture --out ${out}/to_fracture --force)
set_tests_properties(cli.run_to_fracture PROPERTIES FIXTURES_SETUP to_fracture)
add_test(NAME cli.run_to_fracture_outputs COMMAND ${expect} 0 "limit ok" -- bash -c
         "grep -q '\"limited_by\": \"fracture\"' ${out}/to_fracture/summary.json && grep -q '\"lower_bound\": false' ${out}/to_fracture/summary.json && grep -q 'stop_at_fracture = true' ${out}/to_fracture/case.toml && grep -q 'target_forming_height = \"0.07 m\"' ${out}/to_fracture/case.toml && grep -q 'max_stroke = \"0.02 m\"' ${out}/to_fracture/case.toml && echo limit ok")
set_tests_properties(cli.run_to_fracture_outputs PROPERTIES FIXTURES_REQUIRED to_fracture LABELS cli)
find_program(HGMF_PYTHON3_CLI NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HGMF_PYTHON3_CLI NAMES python3)
# Each command refuses only the sector it makes: a 10 deg sector with a core fits the run's
# chamber (90 mm) but not the default compression (10 mm) or pressure-test (40 mm) cylinders.
# hgmf run forms it with those cylinders as they are; hgmf compress is refused naming its
# cylinder's key, and writes nothing; hgmf check takes the case and names each command that
# refuses it, and why, above the resolved case.
set(core_narrow ${small_sector} --set bed.sector_axis=core --set "bed.sector_angle=10 deg")
hgmf_cli_test(run_sector_core_default_cylinders 0 "forming height" run ${core_narrow}
              --out ${out}/run_sector_core_cylinders --force)
hgmf_cli_test(compress_sector_core_narrow 2 "key 'bed.sector_angle': a sector of 10 deg is too narrow.*R = 5 mm.*compression.cylinder_diameter"
              compress ${core_narrow} --out ${out}/compress_sector_core --force)
add_test(NAME cli.compress_sector_core_narrow_writes_nothing
         COMMAND sh -c "test ! -e ${out}/compress_sector_core")
set_tests_properties(cli.compress_sector_core_narrow_writes_nothing PROPERTIES
                     DEPENDS cli.compress_sector_core_narrow LABELS cli)
hgmf_cli_test(check_sector_core_narrow 0 "^# hgmf compress / calibrate refuses this case: .*R = 5 mm.*compression.cylinder_diameter"
              check ${core_narrow})
hgmf_cli_test(check_sector_core_narrow_run_estimate 0 "^# bed of hgmf run: about [0-9]+ particles in the sphere sector section"
              check ${core_narrow})
hgmf_cli_test(check_sector_core_narrow_pressure_test 0 "^# hgmf pressure-test refuses this case: .*R = 20 mm.*pressure_test.cylinder_diameter"
              check ${core_narrow})
# A narrow sector with a core, soft beads and a deep stroke (443 spheres, 10 s): a bead pinched
# between the holder's round and the sheet was pushed through the sheet's face while the walls
# of revolution were two-sided (docs/dem.md, "One-sided walls"); every stage's centres must
# stay outside the core and above the sheet (check_sphere_containment.py).
hgmf_cli_test(run_sector_core_narrow 0 "forming height" run ${core_narrow}
              --set "bed.sphere_normal_stiffness=1e5 N/m" --set "bed.sphere_shear_stiffness=4e4 N/m"
              --set "process.target_forming_height=8 mm" --out ${out}/run_sector_core --force)
set_tests_properties(cli.run_sector_core_narrow PROPERTIES FIXTURES_SETUP run_sector_core_narrow)
add_test(NAME cli.run_sector_core_narrow_contained COMMAND ${expect} 0 "spheres contained" --
         ${HGMF_PYTHON3_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/check_sphere_containment.py
         ${out}/run_sector_core)
set_tests_properties(cli.run_sector_core_narrow_contained PROPERTIES
                     FIXTURES_REQUIRED run_sector_core_narrow LABELS cli)
# The punch-force budget of history.csv closes: free + backed sheet = the sheet's load.
add_test(NAME cli.run_force_budget COMMAND ${expect} 0 "budget ok" -- ${HGMF_PYTHON3_CLI}
         ${CMAKE_CURRENT_SOURCE_DIR}/check_force_budget.py ${out}/to_fracture)
set_tests_properties(cli.run_force_budget PROPERTIES FIXTURES_REQUIRED to_fracture LABELS cli)
# The flange in the holder gap: summary.json's flange_gap and sheet.csv's sigma_33.
add_test(NAME cli.run_flange_gap COMMAND ${expect} 0 "flange gap ok" -- ${HGMF_PYTHON3_CLI}
         ${CMAKE_CURRENT_SOURCE_DIR}/check_flange_gap.py ${out}/to_fracture)
set_tests_properties(cli.run_flange_gap PROPERTIES FIXTURES_REQUIRED to_fracture LABELS cli)
# Without a fracture the height reached is a lower bound, and the answer says what stopped
# the run; a --set of a limit wins over --to-fracture's.
hgmf_cli_test(run_to_fracture_lower_bound 0 "limit: no fracture up to H = [0-9.]+ mm, where the punch reached process.max_stroke: H_max is at least that"
              run ${small_bed} --to-fracture --set "process.max_stroke=2 mm" --out ${out}/to_fracture_bound --force)
# A blank only a little larger than the chamber is drawn out of the holder: that is the
# part's limit (not a lower bound), at the flange's rim.
hgmf_cli_test(run_drawn_out 0 "limit: H_max = [0-9.]+ mm. the blank is drawn out of the holder"
              run ${small_bed} --to-fracture --set "sheet.blank_diameter=92 mm" --out ${out}/drawn_out --force)
set_tests_properties(cli.run_drawn_out PROPERTIES FIXTURES_SETUP drawn_out)
add_test(NAME cli.run_drawn_out_outputs COMMAND ${expect} 0 "drawn out ok" -- bash -c
         "grep -q '\"limited_by\": \"drawn_out\"' ${out}/drawn_out/summary.json && grep -q '\"lower_bound\": false' ${out}/drawn_out/summary.json && grep -q '\"zone\": \"flange\"' ${out}/drawn_out/summary.json && grep -q 'stopped: the blank is drawn out of the holder' ${out}/drawn_out/run.log && grep -q 'stop_at_draw_out = true' ${out}/drawn_out/case.toml && echo drawn out ok")
set_tests_properties(cli.run_drawn_out_outputs PROPERTIES FIXTURES_REQUIRED drawn_out LABELS cli)
hgmf_cli_test(run_help_to_fracture 0 "--to-fracture" run --help)
# The window of a --to-fracture sweep: H_max per case in sweep.csv and the map.
hgmf_cli_test(sweep_to_fracture 0 "sweep: 2 of 2 cases ran to the end" sweep ${cases}/low_flc.toml ${small_bed}
              --to-fracture --vary tools.holder_gap_ratio=1.10,1.20 --out ${out}/sweep_to_fracture --force)
set_tests_properties(cli.sweep_to_fracture PROPERTIES FIXTURES_SETUP sweep_to_fracture)
add_test(NAME cli.sweep_to_fracture_window COMMAND ${expect} 0 "window ok" -- bash -c
         "head -1 ${out}/sweep_to_fracture/sweep.csv | grep -q limit_forming_height_mm,limited_by && test $(grep -c ',fracture,' ${out}/sweep_to_fracture/sweep.csv) -eq 2 && test -s ${out}/sweep_to_fracture/sweep_limit.png && grep -q sweep_limit.png ${out}/sweep_to_fracture/report.html && echo window ok")
set_tests_properties(cli.sweep_to_fracture_window PROPERTIES FIXTURES_REQUIRED sweep_to_fracture LABELS cli)

# A sweep of the small coupled case: two valid cases run, an invalid combination is
# recorded and the others go on (exit 1: not every case ran to the end).
set(small_run --set "bed.height=20 mm" --set bed.size_amplification=5 --set sheet.elements=50
    --set sheet.thickness_points=5 --set "process.target_forming_height=2 mm")
hgmf_cli_test(sweep_small 1 "sweep: 2 of 4 cases ran to the end" sweep ${small_run}
              --vary tools.holder_gap_ratio=1.10,1.20 --vary "sheet.blank_diameter=125 mm,85 mm"
              --out ${out}/sweep --force)
hgmf_cli_test(sweep_bad_value 2 "process.temperature" sweep --vary "process.temperature=200 degC,hot" --out ${out}/sweep_bad)
# A bad value of --vary is named as one (not as the --set that carries it inside hgmf).
hgmf_cli_test(sweep_bad_value_names_vary 2 "^hgmf: error: --vary: key 'process.temperature': 'hot' does not start with a number" sweep --vary "process.temperature=200 degC,hot" --out ${out}/sweep_bad)
hgmf_cli_test(run_small 0 "forming height" run ${small_run} --out ${out}/run_small --force)
set_tests_properties(cli.run_small PROPERTIES FIXTURES_SETUP run_small)
# Its files: the averaged bead pressure, compressed ParaView files with stage 0, the particle
# and sheet fields, the closed pole, the program and command line (check_run_outputs.py).
add_test(NAME cli.run_small_outputs COMMAND ${expect} 0 "run outputs ok" -- ${HGMF_PYTHON3_CLI}
         ${CMAKE_CURRENT_SOURCE_DIR}/check_run_outputs.py ${out}/run_small)
set_tests_properties(cli.run_small_outputs PROPERTIES FIXTURES_REQUIRED run_small LABELS cli)
# [output]: without the ParaView series and the contacts, none of their files is written.
hgmf_cli_test(run_small_no_vtk 0 "forming height" run ${small_run} --set output.vtk=false
              --set output.contacts=false --out ${out}/run_small_no_vtk --force)
set_tests_properties(cli.run_small_no_vtk PROPERTIES FIXTURES_SETUP run_small_no_vtk)
add_test(NAME cli.run_small_no_vtk_outputs COMMAND ${expect} 0 "no vtk ok" -- bash -c
         "cd ${out}/run_small_no_vtk && test -s sheet.csv && test -s pressure.csv && ! test -e particles.pvd && ! test -e sheet_3d && ! test -e contacts_stage1.csv && ! test -e particles_stage0.csv && echo no vtk ok")
set_tests_properties(cli.run_small_no_vtk_outputs PROPERTIES FIXTURES_REQUIRED run_small_no_vtk LABELS cli)
hgmf_cli_test(output_section 0 "pressure_window_beads = 5" check)
# --json: the resolved case, or the error, as JSON on standard output; a run's summary.
add_test(NAME cli.check_json COMMAND ${expect} 0 "json ok" -- bash -c
         "$<TARGET_FILE:hgmf> check --json --set sheet.thickness=1.2mm | ${HGMF_PYTHON3_CLI} -c 'import json,sys; d=json.load(sys.stdin); k=d[\"keys\"][\"sheet.thickness\"]; assert d[\"valid\"] and k == {\"value\": 0.0012, \"unit\": \"m\", \"from\": \"--set\"} and d[\"keys\"][\"output.vtk\"][\"value\"] is True; print(\"json ok\")'")
set_tests_properties(cli.check_json PROPERTIES LABELS cli)
add_test(NAME cli.check_json_error COMMAND ${expect} 0 "json error ok" -- bash -c
         "out=$($<TARGET_FILE:hgmf> check --json --set sheet.thickness=1kg); test $? -eq 2 && echo \"$out\" | ${HGMF_PYTHON3_CLI} -c 'import json,sys; d=json.load(sys.stdin); assert not d[\"valid\"] and d[\"error\"][\"key\"] == \"sheet.thickness\" and d[\"error\"][\"file\"] == \"--set\"; print(\"json error ok\")'")
set_tests_properties(cli.check_json_error PROPERTIES LABELS cli)
# A sector too narrow for the compression and pressure-test cylinders (10 deg with a core,
# beads 15 times their size):
# valid, with the two commands that refuse it and their errors.
add_test(NAME cli.check_json_refusals COMMAND ${expect} 0 "json refusals ok" -- bash -c
         "$<TARGET_FILE:hgmf> check --json --set bed.geometry=sector --set bed.sector_axis=core --set bed.sector_angle=10deg --set bed.size_amplification=15 --set bed.sphere_normal_stiffness=1e5N/m --set bed.sphere_shear_stiffness=4e4N/m | ${HGMF_PYTHON3_CLI} -c 'import json,sys; d=json.load(sys.stdin); r=d[\"refusals\"]; assert d[\"valid\"] and [x[\"commands\"] for x in r] == [\"compress / calibrate\", \"pressure-test\"] and r[0][\"error\"][\"key\"] == \"bed.sector_angle\" and \"compression.cylinder_diameter\" in r[0][\"error\"][\"text\"]; print(\"json refusals ok\")'")
set_tests_properties(cli.check_json_refusals PROPERTIES LABELS cli)
add_test(NAME cli.summary_json COMMAND ${expect} 0 "json ok" -- bash -c
         "$<TARGET_FILE:hgmf> summary ${out}/run_small --json | ${HGMF_PYTHON3_CLI} -c 'import json,sys; d=json.load(sys.stdin); assert d[\"forming_height_mm\"] > 0 and \"program\" in d; print(\"json ok\")'")
set_tests_properties(cli.summary_json PROPERTIES FIXTURES_REQUIRED run_small LABELS cli)
hgmf_cli_test(summary_text 0 "^forming_height_mm = [0-9.]+" summary ${out}/run_small)
set_tests_properties(cli.summary_text PROPERTIES FIXTURES_REQUIRED run_small)
hgmf_cli_test(summary_not_results 2 "holds no summary.json .hgmf run. and no sweep.csv" summary ${cases})
hgmf_cli_test(misspelt_summary 2 "did you mean 'summary'" summry ${cases})
# A combination a sweep refuses names --vary, the option the user gave (not --set).
hgmf_cli_test(sweep_invalid_names_vary 1 "invalid: --vary: key 'sheet.blank_diameter': a blank of 70 mm does not reach the die face"
              sweep --vary "sheet.blank_diameter=70 mm,71 mm" --out ${out}/sweep_invalid --force)
hgmf_cli_test(output_bad_window 2 "key 'output.pressure_window_beads': -1 is out of range" check --set output.pressure_window_beads=-1)
# The full section (wall to wall, no symmetry wall) runs the same case and writes the
# same files; pressure.csv then carries both mirror sides.
hgmf_cli_test(run_small_full 0 "in the full section" run ${small_run} --set bed.slice=full --threads 1
              --out ${out}/run_small_full --force)
set_tests_properties(cli.run_small_full PROPERTIES FIXTURES_SETUP run_small_full)
set(full_out ${out}/run_small_full)
add_test(NAME cli.run_small_full_outputs COMMAND ${expect} 0 "outputs ok" -- bash -c
              "grep -q '\"bed_slice\": \"full\"' ${full_out}/summary.json && test -s ${full_out}/history.csv && test -s ${full_out}/sheet.csv && test -s ${full_out}/particles.pvd && head -1 ${full_out}/pressure.csv | grep -q pressure_minus_r_MPa && test $(wc -l < ${full_out}/pressure.csv) -gt 10 && echo outputs ok")
set_tests_properties(cli.run_small_full_outputs PROPERTIES FIXTURES_REQUIRED run_small_full LABELS cli)
hgmf_cli_test(run_bad_generation 2 "bed.generation" run --set bed.generation=poured --out ${out}/run_bad --force)

# check == run: every check that hgmf run makes, hgmf check makes too, at the file and line
# of the value (a case whose beads fit under the holder passed check and failed in run,
# naming tools.holder_gap_ratio without a location; 0.01 passed check).
hgmf_cli_test(check_beads_under_holder 2 "small_amplification.toml:3: key 'bed.size_amplification': the gap between sheet and holder .0.15 mm. would let particles of 0.14 mm under the holder" check ${cases}/small_amplification.toml)
hgmf_cli_test(run_beads_under_holder 2 "small_amplification.toml:3: key 'bed.size_amplification': the gap between sheet and holder" run ${cases}/small_amplification.toml --out ${out}/run_bad --force)
hgmf_cli_test(check_tiny_amplification 2 "tiny_amplification.toml:2: key 'bed.size_amplification': 0.01 is out of range" check ${cases}/tiny_amplification.toml)
hgmf_cli_test(run_tiny_amplification 2 "tiny_amplification.toml:2: key 'bed.size_amplification': 0.01 is out of range" run ${cases}/tiny_amplification.toml --out ${out}/run_bad --force)
# The bed's size is known before it is made: check prints it, and a bed above
# bed.max_particles is refused in check and run (0.05 made run hang for more than 10 minutes,
# 0.005 die of bad_alloc; both are below the range of bed.size_amplification now).
hgmf_cli_test(check_prints_bed_estimate 0 "# bed of hgmf run: about 27954 particles in the half section, about 42 MB" check)
hgmf_cli_test(check_bed_limit 2 "key 'bed.max_particles': the bed would hold about 2.795e.04 particles .about 0.0419 GB of memory., more than the limit of 20000" check --set bed.max_particles=20000)
hgmf_cli_test(run_bed_limit 2 "key 'bed.max_particles': the bed would hold about 2.795e.04 particles" run --set bed.max_particles=20000 --out ${out}/run_bad --force)
hgmf_cli_test(run_bed_limit_by_size 2 "key 'bed.size_amplification': the bed would hold about 7.765e.04 particles .about 0.116 GB of memory., more than the limit of 50000 .with bed.particle_diameters, bed.height, tools.chamber_diameter, bed.slice, bed.max_particles." run --set bed.size_amplification=1.5 --set tools.holder_gap_ratio=1.01 --set bed.max_particles=50000 --out ${out}/run_bad --force)
hgmf_cli_test(run_amplification_hang 2 "key 'bed.size_amplification': 0.05 is out of range" run --set bed.size_amplification=0.05 --out ${out}/run_bad --force)
hgmf_cli_test(run_amplification_bad_alloc 2 "key 'bed.size_amplification': 0.005 is out of range" run --set bed.size_amplification=0.005 --out ${out}/run_bad --force)
hgmf_cli_test(compress_too_many_particles 2 "key 'compression.particles': 6000000 particles .* more than the limit" compress --set compression.particles=6000000 --out ${out}/compress_bad --force)
# Physical ranges: a sheet of 1e-200 mm crashed run (SIGSEGV in the flow curve), 1e-6 mm
# ended with "vtk revolve: a radius below 0"; the schema refuses both.
hgmf_cli_test(run_sheet_1e-200_mm 2 "key 'sheet.thickness': .1e-200 mm. is out of range" run --set "sheet.thickness=1e-200 mm" --out ${out}/run_bad --force)
hgmf_cli_test(run_sheet_1e-6_mm 2 "key 'sheet.thickness': .1e-6 mm. is out of range" run --set "sheet.thickness=1e-6 mm" --out ${out}/run_bad --force)
# Before a fix these ran on (a bed generation or a crash minutes later): a bound fails fast.
set_tests_properties(cli.run_tiny_amplification cli.run_amplification_hang cli.run_amplification_bad_alloc
                     cli.run_sheet_1e-200_mm cli.run_sheet_1e-6_mm cli.run_beads_under_holder cli.run_bed_limit
                     cli.run_bed_limit_by_size cli.compress_too_many_particles PROPERTIES TIMEOUT 60)

# Nothing lost, nothing silently wrong (test_safety.py): output folders, resume refusals,
# resume after SIGINT, SIGTERM and SIGKILL compared file by file with an uninterrupted run,
# interrupts during the bed generation, the sweep, the TOML nesting limit, the report, the
# bed cache.
find_program(HGMF_PYTHON3_CLI NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HGMF_PYTHON3_CLI NAMES python3)
foreach(group folders resume_refusals resume_signals interrupt_generation sweep toml report
              bed_cache sector_bed_cache)
  add_test(NAME cli.safety_${group}
           COMMAND ${HGMF_PYTHON3_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/test_safety.py
                   $<TARGET_FILE:hgmf> ${CMAKE_CURRENT_BINARY_DIR}/safety/${group} ${group})
  set_tests_properties(cli.safety_${group} PROPERTIES LABELS "cli" TIMEOUT 600
                       ENVIRONMENT "MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig")
endforeach()

# No test uses the user's bed cache (docs/bed_cache.md): runs that keep their bed keep it here.
get_property(cli_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${cli_tests} APPEND PROPERTY ENVIRONMENT
             "HGMF_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/bed-cache")
set_tests_properties(cli.safety_bed_cache cli.safety_sector_bed_cache PROPERTIES TIMEOUT 900)
