# phugoid import as a user runs it: the example files of tests/import/ imported and analysed, and the
# refusals (exit 2, the file and line named) of a file of another format and of a missing file (exit 1).
set(PHUGOID_IMPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/import)
add_test(NAME cli.import_and_analyze
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/import.sh $<TARGET_FILE:phugoid> ${PHUGOID_IMPORT_DIR})
add_test(NAME cli.import_wrong_format
         COMMAND bash ${PHUGOID_EXPECT} $<TARGET_FILE:phugoid> 2
                 "pelican.st:1: not a VSPAERO stability file" import vspaero ${PHUGOID_IMPORT_DIR}/pelican.st
                 --length-unit m)
add_test(NAME cli.import_missing_file
         COMMAND bash ${PHUGOID_EXPECT} $<TARGET_FILE:phugoid> 1
                 "nope.run: No such file or directory" import avl ${PHUGOID_IMPORT_DIR}/pelican.st --run nope.run)
