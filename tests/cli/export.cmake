# phugoid export, the binary as a user runs it: a model the case lacks, a format or option that does
# not apply, a case without trim, each with its exit status and message; and the exported Octave
# script run as a user runs it (skipped, with a message, without Octave's control package).
phugoid_cli_test(export.NoFullModel 2 "configs/mirage-iii.yaml has no full model: it needs the pitch data"
                 export octave configs/mirage-iii.yaml --model full)
phugoid_cli_test(export.NoEtkinForm 2 "configs/navion.yaml has no etkin model"
                 export json configs/navion.yaml --model etkin)
phugoid_cli_test(export.NoCgModelOfEtkin 2 "configs/boeing-747-etkin.yaml has no cg model"
                 export python configs/boeing-747-etkin.yaml --model cg)
phugoid_cli_test(export.UnknownFormat 2 "format: expected octave, matlab, python, json or csv, got \"simulink\""
                 export simulink configs/navion.yaml)
phugoid_cli_test(export.TableIsCsvOnly 2 "--table: applies to export csv only"
                 export json configs/navion.yaml --table transfer_functions)
phugoid_cli_test(export.NoTrim 3 "no trim at H = 0 m, V = 20 m/s"
                 export csv configs/mirage-iii.yaml --set "condition.speed=20 m/s")
add_test(NAME cli.export.OctaveScriptRuns
         COMMAND bash tests/cli/export.sh $<TARGET_FILE:phugoid>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.export.OctaveScriptRuns PROPERTIES SKIP_RETURN_CODE 77)
