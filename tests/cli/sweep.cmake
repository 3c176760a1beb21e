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
