# CLI end to end.
add_test(NAME cli.version COMMAND payload-cli --version)
set_tests_properties(cli.version PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "^payload-cli ${PROJECT_VERSION}")
add_test(NAME cli.help COMMAND payload-cli --help)
set_tests_properties(cli.help PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "Usage: payload-cli")
add_test(NAME cli.unknown_command COMMAND payload-cli frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES LABELS app WILL_FAIL TRUE)
# payload-cli model: a good model prints its chain and motor data; a bad URDF fails (exit 2).
add_test(NAME cli.model.twolink COMMAND payload-cli model ${PROJECT_SOURCE_DIR}/models/twolink/twolink.urdf)
set_tests_properties(cli.model.twolink PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "joint2 +revolute +\\(0, -1, 0\\).*total mass 4 kg.*joint1 +104 +N\\*m +5\\.6")
add_test(NAME cli.model.puma560_json COMMAND payload-cli model ${PROJECT_SOURCE_DIR}/models/puma560/puma560.urdf --json)
set_tests_properties(cli.model.puma560_json PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"dof\": 6.*\"tipLink\": \"flange\".*\"totalMass\": 23\\.451")
add_test(NAME cli.model.bad_urdf COMMAND payload-cli model ${PROJECT_SOURCE_DIR}/tests/core/data/bad_urdf/mimic.urdf)
set_tests_properties(cli.model.bad_urdf PROPERTIES LABELS app WILL_FAIL TRUE)
add_test(NAME cli.model.bad_urdf_message COMMAND payload-cli model ${PROJECT_SOURCE_DIR}/tests/core/data/bad_urdf/mimic.urdf)
set_tests_properties(cli.model.bad_urdf_message PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "mimic\\.urdf: joint 'joint2': mimic")
# Trees: the Panda's fingers are locked (no --tip: the end of the longest chain); xacro leftovers
# are bad input naming xacro (exit 2).
add_test(NAME cli.model.panda_locked COMMAND payload-cli model ${PROJECT_SOURCE_DIR}/models/panda/panda.urdf --json)
set_tests_properties(cli.model.panda_locked PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"dof\": 7.*\"lockedJoints\": \\[.*\"name\": \"panda_finger_joint1\".*\"name\": \"panda_finger_joint2\".*\"tipLink\": \"panda_hand_tcp\"")
add_test(NAME cli.model.xacro
  COMMAND sh -c "\"$<TARGET_FILE:payload-cli>\" model \"${PROJECT_SOURCE_DIR}/tests/core/data/trees/xacro_leftover.urdf\" 2>&1; echo exit=$?")
set_tests_properties(cli.model.xacro PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "run xacro.*exit=2")
# Every solve says whether its motion is inside the URDF's limits.
add_test(NAME cli.solve.limit_violations COMMAND payload-cli solve ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --json)
set_tests_properties(cli.solve.limit_violations PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"constraints\":\\{\"jointPosition\":false.*\"executable\":(true|false).*\"limit_violations\":\\[\\{\"joint\":\"joint1\"")
add_test(NAME cli.model.missing_file COMMAND payload-cli model ${PROJECT_SOURCE_DIR}/no/such/arm.urdf)
set_tests_properties(cli.model.missing_file PROPERTIES LABELS app WILL_FAIL TRUE)

# The paper's case end to end (label paper): `payload-cli maxpayload models/twolink/twolink.json --json`.
add_test(NAME cli.maxpayload.paper COMMAND payload-cli maxpayload ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --json)
set_tests_properties(cli.maxpayload.paper PROPERTIES LABELS "app;paper" PASS_REGULAR_EXPRESSION "\"mp_max\":5\\.5[0-6]")
# The certified search end: exact costates on the paper's case meet the direct limit (6.00 kg).
add_test(NAME cli.maxpayload.certify COMMAND payload-cli maxpayload ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json
  --set solver.costates=\"exact\" --certify --json)
set_tests_properties(cli.maxpayload.certify PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"mp_limit\":6\\.00[0-9]*.*\"search_end\":\"limit\"")
add_test(NAME cli.solve.bad_key COMMAND payload-cli solve ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --set weights.W3=1)
set_tests_properties(cli.solve.bad_key PROPERTIES LABELS app WILL_FAIL TRUE)
add_test(NAME cli.solve.bad_key_message COMMAND payload-cli solve ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --set weights.W3=1)
set_tests_properties(cli.solve.bad_key_message PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "weights\\.W3: unknown key")
add_test(NAME cli.solve.csv COMMAND payload-cli solve ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --csv ${CMAKE_CURRENT_BINARY_DIR}/paper_mp4.csv --samples 11)
set_tests_properties(cli.solve.csv PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "wrote .*paper_mp4.csv \\(11 samples\\)")

# Multiple shooting on the paper's case, with the open-loop replay figures in the JSON.
add_test(NAME cli.maxpayload.shooting COMMAND payload-cli maxpayload ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --set solver.method=shooting --json)
set_tests_properties(cli.maxpayload.shooting PROPERTIES LABELS "app;shooting" PASS_REGULAR_EXPRESSION "\"mp_max\":5\\.5[0-6].*\"replay_terminal_error\"")

# payload-cli limit: the direct maximum payload on the paper's case (docs/reproduction.md: the
# indirect method with exact costates reaches 6.00 kg; the direct limit is about 6.00 kg), and
# the open-loop replay of its torques reached tf.
add_test(NAME cli.limit.paper COMMAND payload-cli limit ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --json)
set_tests_properties(cli.limit.paper PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"mesh_points\":[0-9]+.*\"mp_limit\":6\\.00[0-9]*,\"replay\":\\{.*\"ok\":true.*\"status\":\"converged\"")
# payload-cli sweep: an unknown --param key is bad input (exit 2) and the message names it.
add_test(NAME cli.sweep.bad_param
  COMMAND sh -c "\"$<TARGET_FILE:payload-cli>\" sweep \"${PROJECT_SOURCE_DIR}/models/twolink/twolink.json\" --param weights.W3 --values 0,1 2>&1; echo exit=$?")
set_tests_properties(cli.sweep.bad_param PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "weights\\.W3: unknown key.*exit=2")
set_tests_properties(cli.sweep.bad_param PROPERTIES FAIL_REGULAR_EXPRESSION "mp_max")
# A parallel sweep prints the same payloads as a serial one, and Table 3's paper column (the exact
# points within e = 0.01 kg of the direct limit, 6.003 kg at W2 = 0).
add_test(NAME cli.sweep.serial_equals_parallel
  COMMAND sh -c "p=\"${PROJECT_SOURCE_DIR}/models/twolink/twolink.json\"; cli=\"$<TARGET_FILE:payload-cli>\"; \
a=$(\"$cli\" sweep \"$p\" --param weights.W2 --values 0,0.05 --costates paper,exact --threads 1 --json | grep -o '\"mp_max\":[^,]*'); \
b=$(\"$cli\" sweep \"$p\" --param weights.W2 --values 0,0.05 --costates paper,exact --threads 2 --json | grep -o '\"mp_max\":[^,]*'); \
test -n \"$a\" && test \"$a\" = \"$b\" && echo $a")
set_tests_properties(cli.sweep.serial_equals_parallel PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"mp_max\":5\\.5[0-6][0-9]* \"mp_max\":(5\\.99|6\\.0)[0-9]* \"mp_max\":5\\.9[0-9]* \"mp_max\":(5\\.99|6\\.0)")
# payload-cli limit --trajectory-csv: the trajectory at mp_limit in solve's CSV format (header, q0/qf rows,
# torques within [Uminus, Uplus], payload at the tip, the dynamics at mp_limit).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.limit.csv
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_limit_csv.py $<TARGET_FILE:payload-cli>
            ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json ${CMAKE_CURRENT_BINARY_DIR}/limit_csv)
  set_tests_properties(cli.limit.csv PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "limit csv ok")
endif()

# Bad command lines and inputs (docs/reliability.md, "Bad input"): exit 2 and a message naming
# what is wrong. ARGS is one shell-quoted string; $cli and $m (the paper's project) are set.
function(payload_cli_bad name regex args)
  add_test(NAME cli.bad.${name}
    COMMAND sh -c "cli=\"$<TARGET_FILE:payload-cli>\"; m=\"${PROJECT_SOURCE_DIR}/models/twolink/twolink.json\"; \"$cli\" ${args} 2>&1; echo exit=$?")
  set_tests_properties(cli.bad.${name} PROPERTIES LABELS app TIMEOUT 60 PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
payload_cli_bad(unknown_command "unknown command 'frobnicate' \\(see payload-cli --help\\).*exit=2" "frobnicate")
payload_cli_bad(unknown_option "payload-cli solve: unknown option '--frob'.*exit=2" "solve \"$m\" --frob")
payload_cli_bad(set_needs_value "payload-cli solve: --set needs a value.*exit=2" "solve \"$m\" --set")
payload_cli_bad(set_syntax "--set needs KEY=VALUE, got 'nokey'.*exit=2" "solve \"$m\" --set nokey")
payload_cli_bad(samples "--samples needs a whole number from 2 to 1000000, got 'abc'.*exit=2" "solve \"$m\" --samples abc")
payload_cli_bad(threads "--threads needs a whole number from 1 to 1024, got '0'.*exit=2"
  "sweep \"$m\" --param weights.W2 --values 0,1 --threads 0")
payload_cli_bad(no_project "usage: payload-cli solve PROJECT.*exit=2" "solve")
payload_cli_bad(two_projects "one project file only.*exit=2" "solve \"$m\" \"$m\"")
payload_cli_bad(unknown_motor "motors\\.nosuch: the arm has no moving joint of that name.*exit=2"
  "solve \"$m\" --set 'motors.nosuch={\"stallTorque\":1,\"noLoadSpeed\":1}'")
payload_cli_bad(tf_zero "twolink\\.json: task\\.tf: must be positive \\(travel time, s\\).*exit=2" "solve \"$m\" --set task.tf=0")
payload_cli_bad(not_utf8 "--set: not valid UTF-8 text.*exit=2" "solve \"$m\" --set \"name=$(printf '\\377')\"")
payload_cli_bad(project_over_cap "the project file is 52428801 bytes, over the 50 MB cap.*exit=2"
  "--version >/dev/null; f=\"${CMAKE_CURRENT_BINARY_DIR}/over_cap.json\"; truncate -s 52428801 \"$f\"; \"$cli\" solve \"$f\" 2>&1; e=$?; rm -f \"$f\"; (exit $e)")
payload_cli_bad(urdf_over_cap "the URDF file is 52428801 bytes, over the 50 MB cap.*exit=2"
  "--version >/dev/null; f=\"${CMAKE_CURRENT_BINARY_DIR}/over_cap.urdf\"; truncate -s 52428801 \"$f\"; \"$cli\" model \"$f\" 2>&1; e=$?; rm -f \"$f\"; (exit $e)")

# payload-cli map: --threads 2 equals --threads 1, a cut-off CSV and a SIGINT-stopped run resume to
# the same file (tests/app/check_map_cli.sh); bad grids and flags exit 2 naming the flag.
add_test(NAME cli.map.threads_resume_sigint
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_map_cli.sh $<TARGET_FILE:payload-cli>
          ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json ${CMAKE_CURRENT_BINARY_DIR}/map_cli)
set_tests_properties(cli.map.threads_resume_sigint PROPERTIES LABELS app TIMEOUT 120 PASS_REGULAR_EXPRESSION "map cli ok")
payload_cli_bad(map_grid "payload-cli map: --grid needs NXxNZ \\(e\\.g\\. 40x40\\), got '40'.*exit=2" "map \"$m\" --grid 40")
payload_cli_bad(map_grid_zero "--grid needs a whole number from 1 to 1000, got '0'.*exit=2" "map \"$m\" --grid 0x3")
payload_cli_bad(map_nan "--x: 'nan' is not a finite number.*exit=2" "map \"$m\" --grid 3x3 --x nan:1")
payload_cli_bad(map_range "--z needs A:B with A <= B, got '2:1'.*exit=2" "map \"$m\" --grid 3x3 --z 2:1")
payload_cli_bad(map_planar_section "this arm is planar: its map is in its plane, by --x and --z.*exit=2"
  "map \"$m\" --grid 3x3 --origin 0,0,0 --axes 1,0,0,0,0,1 --extent 0:1,0:1")
payload_cli_bad(map_spatial_needs_section "this arm is spatial: give the plane section by --origin, --axes and --extent.*exit=2"
  "map \"${PROJECT_SOURCE_DIR}/models/puma560/puma560.json\" --grid 3x3")
payload_cli_bad(map_parallel_axes "the two axes are parallel.*exit=2"
  "map \"${PROJECT_SOURCE_DIR}/models/puma560/puma560.json\" --grid 3x3 --origin 0,0,0.5 --axes 1,0,0,2,0,0 --extent 0:1,0:1")
payload_cli_bad(map_branch_spatial "--branch elbow-up: the elbow-up / elbow-down branches are for two-link planar arms.*exit=2"
  "map \"${PROJECT_SOURCE_DIR}/models/puma560/puma560.json\" --grid 3x3 --origin 0,0,0.5 --axes 1,0,0,0,1,0 --extent 0:1,0:1 --branch elbow-up")
payload_cli_bad(map_resume_other_grid "r\\.csv: line 2: cell 0 has x = 0, this grid -2.*exit=2"
  "--version >/dev/null; f=\"${CMAKE_CURRENT_BINARY_DIR}/r.csv\"; printf 'cell,ix,iz,x,y,z,status,mp_max,search_status,solves,time_s\\n0,0,0,0,0,0,unreachable,,,0,0\\n' > \"$f\"; \"$cli\" map \"$m\" --grid 2x2 --resume \"$f\" 2>&1; e=$?; rm -f \"$f\"; (exit $e)")
# --limit and --json: a reachable cell's mp_limit beside its mp_max (IPOPT, about 1 s), an unreachable
# cell's reason.
add_test(NAME cli.map.limit_json
  COMMAND payload-cli map ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --grid 2x1 --x 0.5:2.5 --z 1:1 --limit --threads 1 --json)
set_tests_properties(cli.map.limit_json PROPERTIES LABELS app TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"limit_status\":\"converged\",\"mp_limit\":8\\.65[0-9]*,\"mp_max\":7\\.015625.*\"reason\":\"point is 2\\.69 m from the shoulder.*\"complete\":true")
# One cell at the paper's goal (0, 1.732) m puts the goal at qf = (120°, −60°) (law of cosines) and
# gives the paper's 5.53 kg (Table 2); one cell at its start (1, 0) m with --vary start, the same.
add_test(NAME cli.map.paper_goal
  COMMAND payload-cli map ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --grid 1x1 --x 0:0
          --z 1.7320508075688772:1.7320508075688772 --threads 1 --json)
set_tests_properties(cli.map.paper_goal PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"mp_max\":5\\.53[0-9]*,\"q\":\\[120\\.0000000000[0-9]*,-60\\.0000000000[0-9]*\\]")
add_test(NAME cli.map.paper_start
  COMMAND payload-cli map ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json --grid 1x1 --x 1:1 --z 0:0
          --vary start --threads 1 --json)
set_tests_properties(cli.map.paper_start PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\"mp_max\":5\\.53[0-9]*,\"q\":\\[60\\.0000000000[0-9]*,-120\\.0000000000[0-9]*\\]")
payload_cli_bad(map_empty_range "--x needs A < B for 3 cells along it.*exit=2" "map \"$m\" --grid 3x3 --x 1:1")

# map/sweep --shard K/N and payload-cli merge (tests/app/check_shard_merge.sh): three shards merged
# are the unsharded run's files byte for byte (--no-times); missing, repeated and foreign parts are
# refused (exit 2) naming them; bad --shard values exit 2.
add_test(NAME cli.shard.merge_equals_whole
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_shard_merge.sh $<TARGET_FILE:payload-cli>
          ${PROJECT_SOURCE_DIR}/models/twolink/twolink.json ${CMAKE_CURRENT_BINARY_DIR}/shard_merge)
set_tests_properties(cli.shard.merge_equals_whole PROPERTIES LABELS app TIMEOUT 120 PASS_REGULAR_EXPRESSION "shard merge ok")
set(payload_shard_message "--shard needs K/N with whole numbers 0 <= K < N <= 100000 \\(e\\.g\\. 0/4\\), got")
payload_cli_bad(shard_k_equals_n "${payload_shard_message} '3/3'.*exit=2" "map \"$m\" --grid 3x3 --shard 3/3")
payload_cli_bad(shard_negative "${payload_shard_message} '-1/2'.*exit=2" "map \"$m\" --grid 3x3 --shard -1/2")
payload_cli_bad(shard_zero_shards "${payload_shard_message} '1/0'.*exit=2" "sweep \"$m\" --param weights.W2 --values 0,1 --shard 1/0")
payload_cli_bad(shard_not_a_shard "${payload_shard_message} 'x'.*exit=2" "sweep \"$m\" --param weights.W2 --values 0,1 --shard x")
payload_cli_bad(merge_no_parts "no parts to merge after out\\.csv.*exit=2" "merge out.csv")

# A study in shards on a real single-node Slurm (label slurm; tests/app/slurm_shards.sh starts and
# stops munged, slurmctld and slurmd by scripts/slurm.sh, installing them first when missing):
# sbatch --array over the shards of a map and a sweep, merged, equal to the local run byte for
# byte. Skipped (exit 77) without root or sudo. Not in sanitizer builds: it checks the shards'
# arithmetic and the cluster plumbing, both covered by the default build once.
if(NOT PAYLOAD_SANITIZE)
  add_test(NAME slurm.shards
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_shards.sh $<TARGET_FILE:payload-cli> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/slurm_shards)
  set_tests_properties(slurm.shards PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77
    PASS_REGULAR_EXPRESSION "slurm shards ok")
endif()

# payload-cli's JSON against the golden outputs of tests/app/expected (time fields aside), every
# differing key listed on failure; tests/app/regen_golden.sh BUILD writes them anew.
find_package(nlohmann_json 3.10 REQUIRED)
payload_add_gtest(cli_golden_tests app test_golden_json.cpp)
target_compile_definitions(cli_golden_tests PRIVATE PAYLOAD_CLI="$<TARGET_FILE:payload-cli>")
target_link_libraries(cli_golden_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_golden_tests payload-cli)

# Every verb's flags (docs/cli.md), each with its value's name when it takes one, as the verb's
# flag table (app/cli/FlagTable) states them. Per verb: `VERB --help` exits 0 and lists each flag
# with its description, and no other; an unknown flag exits 2 naming it; a flag the parser
# knows without a value is accepted (`VERB FLAG --help` exits 0); a flag with a value, given
# last, exits 2 naming it.
set(payload_cli_flags_solve "--set KEY=VALUE" "--csv FILE" "--samples N" "--json" "--no-direct-seed")
set(payload_cli_flags_maxpayload ${payload_cli_flags_solve} "--certify" "--no-first-guess")
set(payload_cli_flags_limit "--set KEY=VALUE" "--intervals N" "--no-warm" "--csv FILE" "--trajectory-csv FILE"
  "--samples N" "--replay-refinements N" "--regularisation F" "--no-warm-multipliers" "--ipopt-timing" "--json")
set(payload_cli_flags_sweep "--param KEY" "--values V1,V2,..." "--costates paper,exact" "--set KEY=VALUE"
  "--threads N" "--limit" "--intervals N" "--csv FILE" "--json" "--shard K/N" "--no-times" "--no-direct-seed")
set(payload_cli_flags_map "--set KEY=VALUE" "--grid NXxNZ" "--x A:B" "--z A:B" "--origin x,y,z"
  "--axes ux,uy,uz,vx,vy,vz" "--extent a:b,c:d" "--vary goal|start" "--branch elbow-up|elbow-down|nearest"
  "--csv FILE" "--resume FILE" "--json" "--limit" "--intervals N" "--threads N" "--shard K/N" "--no-times")
set(payload_cli_flags_merge "--json")
set(payload_cli_flags_model "--tip LINK" "--json")
# The word before the flags: the paper's project, the two-link URDF, merge's OUT.csv.
set(payload_cli_word_model "\"${PROJECT_SOURCE_DIR}/models/twolink/twolink.urdf\"")
set(payload_cli_word_merge "out.csv")
foreach(verb solve maxpayload limit sweep map merge model)
  if(DEFINED payload_cli_word_${verb})
    set(word "${payload_cli_word_${verb}}")
  else()
    set(word "\"$m\"")
  endif()
  payload_cli_bad(unknown_flag.${verb} "payload-cli ${verb}: unknown option '--frob'.*exit=2" "${verb} ${word} --frob")
  list(LENGTH payload_cli_flags_${verb} count)
  add_test(NAME cli.help.${verb}.flag_count
    COMMAND sh -c "n=$(\"$<TARGET_FILE:payload-cli>\" ${verb} --help | grep -cE '^  --[a-z-]+( [^ ]+)?  '); echo flag lines=$n")
  set_tests_properties(cli.help.${verb}.flag_count PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "flag lines=${count}\n")
  foreach(entry IN LISTS payload_cli_flags_${verb})
    string(REPLACE " " ";" parts "${entry}")
    list(GET parts 0 flag)
    string(REGEX REPLACE "^--" "" id "${flag}")
    string(REGEX REPLACE "([.|+*?()^$])" "\\\\\\1" entry_re "${entry}")
    # The flag's help line: two spaces, the flag and its value's name, spaces, a description.
    add_test(NAME cli.help.${verb}.${id}
      COMMAND sh -c "\"$<TARGET_FILE:payload-cli>\" ${verb} --help 2>/dev/null; echo exit=$?")
    set_tests_properties(cli.help.${verb}.${id} PROPERTIES LABELS app
      PASS_REGULAR_EXPRESSION "^Usage: payload-cli ${verb} .*\n  ${entry_re}  *[^ \n][^\n]*\n.*exit=0\n$")
    list(LENGTH parts size)
    if(size GREATER 1)
      payload_cli_bad(missing_value.${verb}.${id} "payload-cli ${verb}: ${flag} needs a [a-z ]+\nexit=2" "${verb} ${word} ${flag}")
    else()
      add_test(NAME cli.flag.${verb}.${id}
        COMMAND sh -c "\"$<TARGET_FILE:payload-cli>\" ${verb} ${flag} --help >/dev/null 2>&1; echo exit=$?")
      set_tests_properties(cli.flag.${verb}.${id} PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "^exit=0\n$")
    endif()
  endforeach()
endforeach()
