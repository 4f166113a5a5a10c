# sinew serve's API (docs/serve.md), tested over HTTP: a server on a free port per session,
# driven with urllib (render, errors, budgets, 50 requests at once, path traversal, strokes).
add_test(NAME serve.api
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set(_sanitized)
if(SINEW_SANITIZE)
  set(_sanitized 1)
endif()
set_tests_properties(serve.api PROPERTIES ENVIRONMENT "SINEW=$<TARGET_FILE:sinew>;SINEW_SANITIZE=${_sanitized}"
                     LABELS serve TIMEOUT 120)
