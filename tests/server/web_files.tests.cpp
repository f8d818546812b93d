// The website's static files (server/web_files.h): what is served, and that
// no URL reaches a file outside the served folders.
#include "vakhum/server/web_files.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace vakhum::server {
namespace {

namespace fs = std::filesystem;

class WebFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("vakhum_web_files_" + std::to_string(::getpid()));
    fs::remove_all(root);
    web = root / "web";
    for (const char* file : {"style.css", "modules/mesh_view.js", "package.json", "node_modules/three/build/three.module.js",
                             "node_modules/three/package.json", "node_modules/playwright-core/index.js",
                             "node_modules/uplot/dist/uPlot.min.css", "node_modules/three/README.md"}) {
      fs::create_directories((web / file).parent_path());
      std::ofstream(web / file) << "x";
    }
    std::ofstream(root / "secret.js") << "secret";
    fs::create_symlink(root / "secret.js", web / "node_modules/three/build/escape.js");
    fs::create_symlink(root / "secret.js", web / "modules/escape.js");
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path root, web;
};

TEST_F(WebFiles, serves_our_modules_and_the_vendored_packages) {
  EXPECT_EQ(web_file(web, "/static/style.css"), fs::canonical(web / "style.css"));
  EXPECT_EQ(web_file(web, "/static/modules/mesh_view.js"), fs::canonical(web / "modules/mesh_view.js"));
  EXPECT_EQ(web_file(web, "/vendor/three/build/three.module.js"),
            fs::canonical(web / "node_modules/three/build/three.module.js"));
  EXPECT_EQ(web_file(web, "/vendor/uplot/dist/uPlot.min.css"), fs::canonical(web / "node_modules/uplot/dist/uPlot.min.css"));
  EXPECT_EQ(web_content_type("a/b.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(web_content_type("a/b.css"), "text/css; charset=utf-8");
}

TEST_F(WebFiles, nothing_else_and_nothing_outside) {
  for (const char* url : {"/static/package.json", "/static/node_modules/three/build/three.module.js",
                          "/static/modules/missing.js", "/static/../secret.js", "/static/modules/../../secret.js",
                          "/static/modules/./mesh_view.js", "/static/modules//mesh_view.js", "/static/modules/",
                          "/static/modules/escape.js", "/vendor/three/build/escape.js",
                          "/vendor/three/../playwright-core/index.js", "/vendor/playwright-core/index.js",
                          "/vendor/three/README.md", "/vendor/three", "/vendor/three/", "/vendor/../web/style.css",
                          "/vendor/three/build\\three.module.js",
                          "/vendor/three/%2e%2e/package.json", "/static/modules/.hidden.js", "/etc/passwd",
                          "static/style.css", "/vendor/three//build/three.module.js"}) {
    EXPECT_FALSE(web_file(web, url)) << url;
  }
  EXPECT_FALSE(web_file(web, std::string_view("/static/style.css\0.js", 21)));
}

}  // namespace
}  // namespace vakhum::server
