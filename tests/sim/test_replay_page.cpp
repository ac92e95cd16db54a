// The replay page's assembly (sim/replay_page.cpp): the run's data goes where the template
// says, and nothing in it can end the page's <script> element; a missing or foreign template
// is an error that names it. (The page itself is tested in a browser: sim.ReplayPage.)
#include <cstdio>
#include <fstream>
#include <string>

#include "tandem/sim/replay_page.hpp"

#include <CppUTest/TestHarness.h>

using namespace tandem::sim;

namespace {

std::string writeTemplate(const std::string& name, const std::string& text) {
  const std::string path = std::string(TANDEM_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    replayPage(path, nlohmann::json::object());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_GROUP(ReplayPage){};

TEST(ReplayPage, DataGoesWhereTheTemplateSays) {
  const std::string path =
      writeTemplate("replay_ok.html", "<p>before</p><script><!--TANDEM_RUN--></script><p>after</p>");
  const nlohmann::json data = {{"urdf", "<robot name=\"x\"></robot>"}, {"note", "</script><b>"}};
  const std::string page = replayPage(path, data);
  // The only '<' left between the tags are the template's: the data's are \u003c.
  const std::size_t open = page.find("<script>") + 8, close = page.find("</script>");
  CHECK(close != std::string::npos && close > open);
  const std::string inside = page.substr(open, close - open);
  CHECK(inside.find('<') == std::string::npos);
  STRCMP_EQUAL("<p>after</p>", page.substr(close + 9).c_str());
  // And it reads back as the data (JSON's \u003c is '<').
  CHECK(nlohmann::json::parse(inside) == data);
}

TEST(ReplayPage, MissingTemplateIsNamed) {
  const std::string path = std::string(TANDEM_TEST_TMP) + "/no_such_template.html";
  std::remove(path.c_str());
  const std::string e = errorOf(path);
  CHECK(e.find(path) != std::string::npos);
  CHECK(e.find("missing") != std::string::npos);
}

TEST(ReplayPage, TemplateWithoutOnePlaceholderIsRefused) {
  for (const char* text : {"<html></html>", "<!--TANDEM_RUN--><!--TANDEM_RUN-->"}) {
    const std::string path = writeTemplate("replay_bad.html", text);
    const std::string e = errorOf(path);
    CHECK(e.find(path) != std::string::npos);
    CHECK(e.find("one <!--TANDEM_RUN--> expected") != std::string::npos);
  }
}
