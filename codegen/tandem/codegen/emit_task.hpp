// Emits a task as C++: a header and a source whose tables are `const` arrays (flash on
// the target), built by the same TaskTables the host uses at run time. Deterministic: the
// same input gives byte-identical files; a comment names the SHA-256 of the inputs.
#pragma once

#include <cstddef>
#include <string>

#include "tandem/codegen/task_file.hpp"

namespace tandem::codegen {

struct EmittedTask {
  std::string header;        // <name>_task.hpp
  std::string source;        // <name>_task.cpp
  std::string input_sha256;  // of the task file and the demonstration file
  std::size_t table_bytes;   // memory the tables take
};

// Renders the files (nothing written). `name` must be a C++ identifier.
EmittedTask emitTask(const TaskDescription& task, const std::string& name);

// Writes <dir>/<name>_task.hpp and .cpp through temporary files and renames.
void writeTask(const EmittedTask& emitted, const std::string& name, const std::string& dir);

// SHA-256 (hex) of the concatenated contents of the files.
std::string sha256OfFiles(const std::string& first, const std::string& second);

bool isIdentifier(const std::string& name);

}  // namespace tandem::codegen
