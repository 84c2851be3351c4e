# The manual against the repository: links resolve, docs/examples run (check_docs.py).
add_test(NAME Docs.LinksResolveAndExamplesRun
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:rescue>)
