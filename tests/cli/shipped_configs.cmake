# Every shipped config runs, and its output carries a value the spec gives for it
# (docs/model.md §3), as a user sees it.
phugoid_cli_test(config.mirage_iii 0 "-0.00350826" analyze configs/mirage-iii.yaml --format csv)
phugoid_cli_test(config.mirage_iii_table 0 "84.1642" analyze configs/mirage-iii.yaml --format table)
phugoid_cli_test(config.mirage_iii_constant_density 0 "-0.0105273" analyze configs/mirage-iii-constant-density.yaml --format csv)
phugoid_cli_test(config.mirage_iii_12km 0 "-0.004160340" analyze configs/mirage-iii-12km.yaml --format csv)
phugoid_cli_test(config.airbus_linear 0 "-0.0011678" analyze configs/airbus-linear.yaml --format csv)
phugoid_cli_test(config.aircraft_plus_trim 0 "15591.18" analyze configs/mirage-iii-aircraft.yaml configs/sea-level-200mps.yaml --format csv)
phugoid_cli_test(config.set_override 0 "Mirage III,12000," analyze configs/mirage-iii.yaml --set "condition.altitude=12 km" --format csv)
phugoid_cli_test(config.json 0 "\"kind\": \"oscillatory\"" analyze configs/mirage-iii.yaml --format json)
phugoid_cli_test(config.responses_csv 0 "Airbus (linear model),1,H_m,32.75" analyze configs/airbus-linear.yaml --format csv --table responses)
# The full model's configs: the spec's roots, as the table prints them (docs/model.md §4.9; every
# value is checked in tests/test_published_configs.cpp).
phugoid_cli_test(config.navion 0 "phugoid       -0.0274685 ± 0.214155i" analyze configs/navion.yaml --format table)
phugoid_cli_test(config.navion_nelson 0 "short period  -2.50847 ± 2.59149i" analyze configs/navion-nelson.yaml --format table)
phugoid_cli_test(config.boeing_747_approach 0 "0.139637  0.0124211" analyze configs/boeing-747-approach.yaml --format table)
phugoid_cli_test(config.boeing_747_etkin 0 "phugoid       -0.00329056 ± 0.0672346i" analyze configs/boeing-747-etkin.yaml --format table)
phugoid_cli_test(config.airbus 0 "Airbus (notes, with pitch data)" analyze configs/airbus.yaml --format csv)
phugoid_cli_test(atmosphere.csv 0 "11000,216.65,22632.0" atmosphere --from 0 --to "20 km" --step "1 km" --format csv)
phugoid_cli_test(version 0 "built with Eigen" --version)
phugoid_cli_test(help 0 "Exit status" analyze --help)
phugoid_cli_test(no_trim_alpha_max 3 "alpha_max 26 deg" analyze configs/mirage-iii.yaml --set "condition.speed=50 m/s")
phugoid_cli_test(bad_command_line 2 "format" analyze configs/mirage-iii.yaml --format xml)
phugoid_cli_test(no_subcommand 2 "subcommand" )
