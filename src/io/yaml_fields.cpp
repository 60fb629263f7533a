#include "io/yaml_fields.hpp"

#include <cmath>

#include "io/text_lines.hpp"

namespace uno::io {
namespace {

std::string dotted(const YamlBlock& block, const char* key) {
  return block.name.empty() ? std::string(key) : block.name + "." + key;
}

int key_line(const YamlFile& file, const YamlBlock& block, const char* key) {
  const int line = file.line_of_key(key, block.line);
  return line > 0 ? line : block.line;
}

Result<cv::FileNode> require(const YamlFile& file, const YamlBlock& block, const char* key) {
  const cv::FileNode node = block.node[key];
  if (node.empty() || node.isNone()) return field_error(file, block, key, "missing");
  return node;
}

Result<std::vector<double>> numbers_of(const YamlFile& file, const YamlBlock& block, const char* key,
                                       const cv::FileNode& seq) {
  if (!seq.isSeq()) return field_error(file, block, key, "expected a sequence of numbers");
  std::vector<double> values;
  values.reserve(seq.size());
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const cv::FileNode item = seq[static_cast<int>(i)];
    const double value = item.isInt() || item.isReal() ? static_cast<double>(item) : 0.0;
    if (!(item.isInt() || item.isReal()) || !std::isfinite(value)) {
      return field_error(file, block, key, "element " + std::to_string(i) + " is not a finite number");
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace

YamlBlock yaml_root(const YamlFile& file) { return {file.root(), 0, ""}; }

bool has_key(const YamlBlock& block, const char* key) {
  const cv::FileNode node = block.node[key];
  return !node.empty() && !node.isNone();
}

Error field_error(const YamlFile& file, const YamlBlock& block, const char* key, const std::string& what) {
  return input_error(location(file.path(), key_line(file, block, key)) + dotted(block, key) + ": " + what);
}

Result<YamlBlock> read_block(const YamlFile& file, const YamlBlock& block, const char* key) {
  auto node = require(file, block, key);
  if (!node.ok()) return node.error();
  if (!node->isMap()) return field_error(file, block, key, "expected a map of keys");
  return YamlBlock{*node, key_line(file, block, key), dotted(block, key)};
}

Result<std::string> read_string(const YamlFile& file, const YamlBlock& block, const char* key) {
  auto node = require(file, block, key);
  if (!node.ok()) return node.error();
  if (!node->isString()) return field_error(file, block, key, "expected a string");
  return node->string();
}

Result<int> read_int(const YamlFile& file, const YamlBlock& block, const char* key) {
  auto node = require(file, block, key);
  if (!node.ok()) return node.error();
  if (!node->isInt()) return field_error(file, block, key, "expected an integer");
  return static_cast<int>(*node);
}

Result<std::vector<double>> read_numbers(const YamlFile& file, const YamlBlock& block, const char* key) {
  auto node = require(file, block, key);
  if (!node.ok()) return node.error();
  return numbers_of(file, block, key, *node);
}

Result<YamlMatrix> read_matrix(const YamlFile& file, const YamlBlock& block, const char* key) {
  auto node = require(file, block, key);
  if (!node.ok()) return node.error();
  YamlMatrix matrix;
  if (node->isSeq()) {
    auto data = numbers_of(file, block, key, *node);
    if (!data.ok()) return data.error();
    matrix.data = std::move(*data);
    matrix.rows = 1;
    matrix.cols = static_cast<int>(matrix.data.size());
    return matrix;
  }
  auto inner = read_block(file, block, key);
  if (!inner.ok()) return field_error(file, block, key, "expected a matrix {rows, cols, data} or a sequence");
  auto data = read_numbers(file, *inner, "data");
  if (!data.ok()) return data.error();
  matrix.data = std::move(*data);
  const auto count = static_cast<int>(matrix.data.size());
  matrix.rows = has_key(*inner, "rows") ? static_cast<int>(inner->node["rows"]) : 1;
  matrix.cols = has_key(*inner, "cols") ? static_cast<int>(inner->node["cols"]) : count;
  const bool shape_ok = matrix.rows > 0 && matrix.cols > 0 && matrix.rows <= count && matrix.cols <= count &&
                        matrix.rows * matrix.cols == count;
  if (!shape_ok) {
    return field_error(file, block, key,
                       "rows x cols = " + std::to_string(matrix.rows) + "x" + std::to_string(matrix.cols) +
                           " does not match " + std::to_string(count) + " data values");
  }
  return matrix;
}

}  // namespace uno::io
