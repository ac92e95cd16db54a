// The benchmark's results and their reports: one row per shape, method and training
// (results.csv, results.json: the same columns, visitColumns), and the tables of
// results.md (means per method over shapes and trainings beside the published figures,
// per shape the means over the trainings).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tandem/lasa/benchmark.hpp"

namespace tandem::lasa {

struct ShapeResult {
  std::string shape;
  std::vector<MethodScores> methods;
};

// The published figures' set: every shape but the Multi_Models ones.
bool singlePattern(const std::string& shape);

// A row's columns by name, in order.
template <class Column>
void visitColumns(const ShapeResult& r, const MethodScores& m, Column&& column) {
  column("shape", r.shape);
  column("single_pattern", singlePattern(r.shape));
  column("method", std::string(methodName(m.method)));
  column("demonstration", m.demonstration);
  column("training", m.training);
  column("components", m.components);
  column("train_s", m.train_seconds);
  column("query_us", 1e6 * m.query_seconds);
  TestScores::members([&](const char* name, auto member) { column(name, m.scores.*member); });
  column("test_starts", 3);  // the test demonstrations
}

std::string resultsCsv(const std::vector<ShapeResult>& results);
nlohmann::json resultsJson(const std::vector<ShapeResult>& results);
std::string resultsMarkdown(const std::vector<ShapeResult>& results, const BenchmarkOptions& options);
// The overall table over every evaluated shape (results.md's last overall table).
std::string overallText(const std::vector<ShapeResult>& results);

std::string fixed(double v, int digits);  // v with `digits` decimals

}  // namespace tandem::lasa
