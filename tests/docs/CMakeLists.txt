# The documentation names only what exists: case ids, relative links (and
# their anchors), repository paths and file names in README.md and docs/
# (check_docs.py, standard library only; python3 comes with
# scripts/install-deps) ...
add_test(NAME docs_references COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py
         --root ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_references PROPERTIES LABELS unit)
# ... and the checker finds what it is for (its own small pages, one defect
# of each kind, beside correct ones).
add_test(NAME docs_references_selftest COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py --self-test)
set_tests_properties(docs_references_selftest PROPERTIES LABELS unit)
