# The README's tour, run as written (tour_test.sh).
add_test(NAME readme.tour
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tour_test.sh ${PROJECT_SOURCE_DIR}/README.md
                 $<TARGET_FILE:hsfanim> ${CMAKE_CURRENT_BINARY_DIR}/tour)
