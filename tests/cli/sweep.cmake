# phugoid sweep as a user runs it: exit codes, messages, and a closed pipe.
set(M configs/mirage-iii.yaml)
phugoid_cli_test(sweep.csv 0 "3000,200,Mirage III,3000,200," sweep ${M} --vary condition.altitude=0:9000:3000 --vary condition.speed=100:250:50 --format csv)
phugoid_cli_test(sweep.engines 0 "ramjet,Mirage III" sweep ${M} --vary aircraft.engine=rocket,ramjet,subsonic_jet,turboprop --format csv)
phugoid_cli_test(sweep.failed_points 4 "no_trim: alpha" sweep ${M} --vary condition.speed=40:250:10 --format csv)
phugoid_cli_test(sweep.unknown_key 2 "--vary:1:11: condition.altitud: unknown key; did you mean \"altitude\"?" sweep ${M} --vary condition.altitud=0:100:10)
phugoid_cli_test(sweep.zero_step 2 "the step of the range must be > 0" sweep ${M} --vary condition.speed=100:200:0)
phugoid_cli_test(sweep.empty_range 2 "empty range" sweep ${M} --vary condition.speed=200:100:10)
phugoid_cli_test(sweep.too_many_points 2 "more than the limit of 100000000" sweep ${M} --vary condition.altitude=0:9999:1 --vary condition.speed=100:299.99:0.01)
phugoid_cli_test(sweep.help 0 "--vary" sweep --help)
phugoid_cli_test(sweep.missing_vary 2 "--vary" sweep ${M})

# A closed pipe ends a long sweep at once and quietly: no message, and well before the 10^6 points.
add_test(NAME cli.sweep_closed_pipe
         COMMAND bash -c "err=$(mktemp); start=$(date +%s); $<TARGET_FILE:phugoid> sweep ${M} --vary condition.altitude=0:14985:15 --vary condition.speed=150:299.85:0.15 --format csv 2>$err | head -n 3 >/dev/null; status=$?; test ! -s $err || { cat $err; status=1; }; rm -f $err; test $(( $(date +%s) - start )) -lt 30 || status=1; exit $status"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The same when SIGPIPE is ignored (as some parents leave it): the write fails with EPIPE, and the
# sweep stops with exit code 0 and no message.
add_test(NAME cli.sweep_closed_pipe_sigpipe_ignored
         COMMAND bash -c "trap '' PIPE; err=$(mktemp); $<TARGET_FILE:phugoid> sweep ${M} --vary condition.altitude=0:14985:15 --vary condition.speed=150:299.85:0.15 --format csv 2>$err | head -n 3 >/dev/null; codes=(\${PIPESTATUS[@]}); status=0; test \${codes[0]} -eq 0 || { echo \"exit code \${codes[0]}\"; status=1; }; test ! -s $err || { cat $err; status=1; }; rm -f $err; exit $status"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Regression guard: an interrupted 4-million-point `sweep --output` left a 313 MB temporary file.
foreach(signal INT TERM HUP)
  add_test(NAME cli.sweep_interrupted_${signal}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_interrupt.sh $<TARGET_FILE:phugoid> ${signal}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# --shard K/N as a cluster job runs it: the shard files concatenated are the whole sweep's file,
# byte for byte, and each shard exits 4 only for failed points of its own (40..90 m/s have no trim).
add_test(NAME cli.sweep_shards_concatenate
         COMMAND bash -c "d=$(mktemp -d); s='sweep ${M} --vary condition.speed=40:250:10 --vary condition.altitude=0:9000:3000 --format csv'; $<TARGET_FILE:phugoid> $s --output $d/whole.csv 2>/dev/null; test $? -eq 4 || exit 1; codes=''; for k in 1 2 3; do $<TARGET_FILE:phugoid> $s --shard $k/3 --output $d/part$k.csv 2>/dev/null; codes=\"$codes$?\"; done; cat $d/part1.csv $d/part2.csv $d/part3.csv | cmp - $d/whole.csv; status=$?; rm -rf $d; test \"$codes\" = 400 || { echo \"exit codes $codes\"; status=1; }; exit $status"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
phugoid_cli_test(sweep.shard_zero 2 "--shard:1:1: K is 0" sweep ${M} --vary condition.speed=100:200:50 --shard 0/4)
phugoid_cli_test(sweep.shard_past_n 2 "--shard:1:1: shard 5 of only 4" sweep ${M} --vary condition.speed=100:200:50 --shard 5/4)
phugoid_cli_test(sweep.shard_junk 2 "--shard:1:3: N is not a whole number" sweep ${M} --vary condition.speed=100:200:50 --shard 1/x)
phugoid_cli_test(sweep.shard_table 2 "--shard: applies to --format csv, tsv and json only" sweep ${M} --vary condition.speed=100:200:50 --shard 1/2 --format table)
phugoid_cli_test(sweep.unit_column 0 "condition.altitude,condition.altitude_ft,name" sweep ${M} --vary "condition.altitude=0:40000:1000 ft" --format csv)
# --vary grids in decimal: the "11 km" point of 1.7:12.2:0.3 km is 11000 m, not 10999.999999999998.
phugoid_cli_test(sweep.decimal_grid 0 "11000,11,11000" sweep ${M} --vary "condition.altitude=1.7:12.2:0.3 km" --columns condition.altitude,condition.altitude_km,altitude_m --format csv)
# Decimal commas: a repeated value of a list, a comma in a range; speed and Mach varied together.
phugoid_cli_test(sweep.decimal_comma_list 2 "repeated in the list \"0,4,0,5\" (items 1 and 3)" sweep ${M} --vary aircraft.k=0,4,0,5)
phugoid_cli_test(sweep.decimal_comma_list_hint 2 "use '.' for decimals, as in 0.4,0.5" sweep ${M} --vary aircraft.k=0,4,0,5)
phugoid_cli_test(sweep.decimal_comma_range 2 "--vary:1:26: condition.speed: a comma in the range" sweep ${M} --vary condition.speed=100:200:0,5)
phugoid_cli_test(sweep.speed_and_mach 2 "condition.mach: varied together with condition.speed" sweep ${M} --vary condition.speed=100,200 --vary condition.mach=0.5,0.6)
