# The web edition (docs/web.md): web.site builds the site with emscripten into the build tree (the
# fixture; skipped where emscripten is absent), web.page opens it in headless Chromium.
set(PHONG_WEB_TEST_DIR ${CMAKE_BINARY_DIR}/web)
add_test(NAME web.site
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_site.sh ${CMAKE_SOURCE_DIR} ${PHONG_WEB_TEST_DIR})
set_tests_properties(web.site PROPERTIES LABELS web TIMEOUT 1800 SKIP_RETURN_CODE 77
                     FIXTURES_SETUP web_site)
add_test(NAME web.page
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web_page_test.py ${PHONG_WEB_TEST_DIR}/site
          $<TARGET_FILE:phong-demo> ${CMAKE_SOURCE_DIR})
set_tests_properties(web.page PROPERTIES LABELS web TIMEOUT 600 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED web_site)
phong_test_environment(web.page)

# The page's key names, natively (src/web/web_keys.cpp is plain C++): every key the desktop binds.
if(PHONG_BUILD_VIEWER)
  phong_add_test(web_keys_test SOURCES web_keys_test.cpp ${CMAKE_SOURCE_DIR}/src/web/web_keys.cpp
    LIBS phong_viewer LABELS viewer-logic)
endif()
