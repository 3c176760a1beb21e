# The plausibility checks on every route (issue 21 items 2, 3 and 6), through the binary: the same
# checks for a value from a file, --set and --vary, and for the trim of every command; each a
# warning, and under --strict an error (exit 2).
set(P tests/plausibility/mirage-no-alpha-max.yaml)
# --vary's bare numbers get the checks of --set's, once for the axis.
phugoid_cli_test(plausible.vary_bare_slope_strict 2 "phugoid: error: --vary:1:19: aircraft.CL_alpha: \"0.03\" is read in SI units as 0.03 /rad, outside the plausible 1 to 10 /rad; did you mean \"0.03 /deg\"? (2 of the 2 values, 0.03 to 0.04, of --vary \"aircraft.CL_alpha=0.03,0.04\") (an error under --strict)" --strict sweep ${P} --vary aircraft.CL_alpha=0.03,0.04)
phugoid_cli_test(plausible.vary_bare_slope 0 "phugoid: warning: --vary:1:19: aircraft.CL_alpha: \"0.03\" is read in SI units" sweep ${P} --vary aircraft.CL_alpha=0.03,0.04)
phugoid_cli_test(plausible.set_bare_slope_strict 2 "--set:1:19: aircraft.CL_alpha: \"0.03\" is read in SI units as 0.03 /rad" --strict sweep ${P} --set aircraft.CL_alpha=0.03 --vary condition.speed=100,200)
# A trim above 30 deg with no alpha_max, on every command.
phugoid_cli_test(plausible.steep_trim_response 0 "aircraft.alpha_max: not given, and the trim angle of attack is" response ${P} --set condition.speed=20 --format csv)
phugoid_cli_test(plausible.steep_trim_step 0 "aircraft.alpha_max: not given, and the trim angle of attack is" step ${P} --set condition.speed=20 --dthrust 0.05 --format csv)
phugoid_cli_test(plausible.steep_trim_sweep 0 "phugoid: warning: --vary: aircraft.alpha_max: not given, and the trim angle of attack is above 30 deg at 2 of the 3 points" sweep ${P} --vary condition.speed=10,20,200)
phugoid_cli_test(plausible.steep_trim_strict_sweep 2 "above 30 deg at 2 of the 3 points" --strict sweep ${P} --vary condition.speed=10,20,200)
phugoid_cli_test(plausible.steep_trim_strict_step 2 "above 30 deg: linear lift and parabolic drag do not hold there (an error under --strict)" step ${P} --set condition.speed=20 --dthrust 0.05 --strict)
# A Mach number beyond the incompressible polar.
phugoid_cli_test(plausible.mach_5 0 "condition.mach: the flight Mach number is 5, above 0.7" analyze configs/mirage-iii.yaml --set condition.mach=5 --format csv)
phugoid_cli_test(plausible.mach_5_strict 2 "condition.mach: the flight Mach number is 5, above 0.7" --strict analyze configs/mirage-iii.yaml --set condition.mach=5)
