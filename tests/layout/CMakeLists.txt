# The rooms' include direction (docs/architecture.md): a room includes only what it links.
add_test(NAME Layout.RoomsIncludeOnlyWhatTheyLink
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_rooms.py ${PROJECT_BINARY_DIR}/rooms.json
                 ${PROJECT_SOURCE_DIR})
