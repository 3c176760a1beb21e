# phugoid response and phugoid step as a user runs them: exit codes, the interface's columns and
# values the spec or the physics give (docs/model.md §3.1, notes App. 1 with errata #5/#6).
phugoid_cli_test(response.CsvColumns 0 "t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg,dV_hat_aperiodic,dV_hat_oscillatory"
                 response configs/mirage-iii.yaml --format csv)
phugoid_cli_test(response.NonlinearColumns 0 ",dV_hat_nonlinear,dV_mps_nonlinear,dH_m_nonlinear,gamma_rad_nonlinear,gamma_deg_nonlinear"
                 response configs/mirage-iii-12km.yaml --nonlinear --format csv)
phugoid_cli_test(response.GridWithUnits 0 "\n1199.5,"
                 response configs/mirage-iii.yaml --t-end "20 min" --dt "0.5 s" --format csv)
phugoid_cli_test(response.DecayTableErrata5 0 "0.4309" response configs/mirage-iii.yaml --format table)
phugoid_cli_test(response.DecayTableErrata6 0 "0.02492" response configs/mirage-iii.yaml --format table)
phugoid_cli_test(response.Json 0 "\"peaks_nonlinear\"" response configs/mirage-iii.yaml --nonlinear --format json)
phugoid_cli_test(response.AirbusSecondPerturbation 0 "\"H_m\": 100.0" response configs/airbus-linear.yaml --perturbation 2 --format json)
phugoid_cli_test(response.Help 0 "ln(100)/min(|s1|, |a|)" response --help)
phugoid_cli_test(response.BadDt 2 "--dt: expected a time > 0" response configs/mirage-iii.yaml --dt 0)
phugoid_cli_test(response.DtWrongUnit 2 "--dt" response configs/mirage-iii.yaml --dt "2 m")
phugoid_cli_test(response.TooManyPoints 2 "more than the limit" response configs/mirage-iii.yaml --t-end 1e7 --dt 1)
phugoid_cli_test(response.BadPerturbation 2 "--perturbation: expected 1 to 1" response configs/mirage-iii.yaml --perturbation 2)
phugoid_cli_test(response.NonlinearNeedsAircraft 2 "linear_model" response configs/airbus-linear.yaml --nonlinear)
phugoid_cli_test(response.NoTrim 3 "alpha_max 26 deg" response configs/mirage-iii.yaml --set "condition.speed=50 m/s")
phugoid_cli_test(step.ThrustStepClimbs 0 "1041.6" step configs/mirage-iii.yaml --dthrust 0.1 --format table)
phugoid_cli_test(step.JsonSteadyState 0 "\"steady_state\": {" step configs/mirage-iii.yaml --dalpha "1 deg" --format json)
phugoid_cli_test(step.NonlinearRetrim 0 "nonlinear re-trim" step configs/mirage-iii.yaml --dthrust 0.1 --nonlinear --format table)
phugoid_cli_test(step.ConstantDensityClimbs 0 "steady climb" step configs/mirage-iii-constant-density.yaml --dthrust 0.1 --format table)
phugoid_cli_test(step.RocketRates 0 "\"H_mps\"" step configs/mirage-iii.yaml --set aircraft.engine=rocket --dthrust 0.1 --format json)
phugoid_cli_test(step.CsvColumns 0 "t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg\n0,0,0,0,0,0" step configs/mirage-iii.yaml --dthrust 0.1 --format csv)
phugoid_cli_test(step.Help 0 "within 5 %" step --help)
phugoid_cli_test(step.BadDalpha 2 "--dalpha" step configs/mirage-iii.yaml --dalpha "1 m")
phugoid_cli_test(step.BadDthrust 2 "--dthrust" step configs/mirage-iii.yaml --dthrust -2)
phugoid_cli_test(step.NoBMatrix 2 "U_alpha" step configs/airbus-linear.yaml --dthrust 0.1)
phugoid_cli_test(step.EtkinCsvColumns 0 "t_s,du_mps,dV_hat,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,dtheta_deg\n0,0,0,0,0,0,0,0,0"
                 step configs/boeing-747-etkin.yaml --model etkin --delevator "-1 deg" --format csv)
phugoid_cli_test(step.EtkinThrustStepClimbs 0 "Δγ = Δθ − Δα ="
                 step configs/boeing-747-etkin.yaml --model etkin --dthrust 0.1 --format table)
phugoid_cli_test(step.EtkinJson 0 "\"model\": \"etkin\"" step configs/boeing-747-etkin.yaml --model etkin --delevator "-1 deg" --format json)
phugoid_cli_test(step.EtkinNotNonlinear 2 "Etkin & Reid's form has no nonlinear equations"
                 step configs/boeing-747-etkin.yaml --model etkin --delevator "-1 deg" --nonlinear)
phugoid_cli_test(step.EtkinNeedsModelEtkin 2 "phugoid response and step take it with --model etkin"
                 step configs/boeing-747-etkin.yaml --delevator "-1 deg" --model full)

# The plotting scripts draw every figure (SVG, PNG, PDF) and any sweep's figures without a gnuplot
# message (skipped, with a message, without gnuplot).
add_test(NAME scripts.Plots
         COMMAND bash tests/cli/plots-test.sh $<TARGET_FILE:phugoid>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.Plots PROPERTIES SKIP_RETURN_CODE 77)

# plots.sh as installed (cmake --install into a scratch prefix with a space in its path), run from a
# user's folder: the user's relative cases, sweep and --out folder, the installed binary and catalog,
# the gnuplot scripts by hand in Portuguese, and the source tree's default binaries.
add_test(NAME scripts.PlotsInstalled
         COMMAND bash tests/cli/plots-installed.sh $<TARGET_FILE:phugoid> ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.PlotsInstalled PROPERTIES SKIP_RETURN_CODE 77)

# The sweep figures as a reader sees them: keys clear of the plot's frame, units as the sweep gave
# them (ft, kt), few points marked, y labels drawn (read from the SVG's geometry and texts).
add_test(NAME scripts.PlotsSweepLayout
         COMMAND bash tests/cli/plots-sweep-layout.sh $<TARGET_FILE:phugoid>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.PlotsSweepLayout PROPERTIES SKIP_RETURN_CODE 77)
