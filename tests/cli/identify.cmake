# phugoid identify and simulate-flight-test, the binary as a user runs it: the shipped flight test,
# and every refusal and error of a bad recording, each with its exit status and located message.
add_test(NAME cli.identify
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/identify.sh $<TARGET_FILE:phugoid> ${PROJECT_SOURCE_DIR})
