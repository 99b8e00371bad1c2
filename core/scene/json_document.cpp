#include "scene/json_document.h"

#include <algorithm>
#include <optional>
#include <unordered_set>
#include <utility>
#include <vector>

#include "scene/message_text.h"
#include "scene/scene_loader.h"

namespace cgw::scene_io {

namespace {

// A valid scene nests 6 deep (root, meshes, a mesh, triangles, a triangle, a vertex); the limit
// leaves room for the reserved sections and stops inputs like "[[[[..." from eating memory.
constexpr std::size_t kMaxNestingDepth = 32;
// nlohmann reports a number literal beyond a double's range (1e999) as out_of_range.406.
constexpr int kNumberOverflowId = 406;
constexpr std::size_t kMaxMessageBytes = 240;

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 2, column 7:
// syntax error while parsing value - ..."; keep only the part after the position, which we
// report ourselves.
std::string parse_error_text(std::string what) {
  constexpr std::string_view kIdPrefix = "[json.exception.";
  constexpr std::string_view kIdEnd = "] ";
  constexpr std::string_view kPositionPrefix = "parse error";
  constexpr std::string_view kSeparator = ": ";
  if (what.starts_with(kIdPrefix)) {
    const std::size_t end = what.find(kIdEnd);
    if (end != std::string::npos) what.erase(0, end + kIdEnd.size());
  }
  if (what.starts_with(kPositionPrefix)) {
    const std::size_t end = what.find(kSeparator);
    if (end != std::string::npos) what.erase(0, end + kSeparator.size());
  }
  return shorten(what, kMaxMessageBytes);
}

// Builds the document from nlohmann's SAX events, tracking the JSON path of the value being read
// so that the checks nlohmann does not make can name the place.
class DocumentBuilder final : public nlohmann::json_sax<Json> {
 public:
  DocumentBuilder(std::string_view text, const std::string& source)
      : text_(text), source_(source) {}

  bool null() override { return add(Json(nullptr)); }
  bool boolean(bool value) override { return add(Json(value)); }
  bool number_integer(number_integer_t value) override { return add(Json(value)); }
  bool number_unsigned(number_unsigned_t value) override { return add(Json(value)); }
  bool number_float(number_float_t value, const string_t& /*literal*/) override {
    return add(Json(value));
  }
  bool string(string_t& value) override { return add(Json(std::move(value))); }
  bool binary(binary_t& /*value*/) override { return true; }  // JSON text has no binary values
  bool start_object(std::size_t /*elements*/) override { return open(Json::object()); }
  bool start_array(std::size_t /*elements*/) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& name) override {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(name).second) {
      return reject(key_path(frame.path, name), "duplicate key " + quoted_text(name) +
                                                    "; a key may appear only once per object");
    }
    frame.pending_key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const Json::exception& error) override {
    // `position` counts read characters from 1 and ends on the offending one (or one past the
    // end of the text for an unexpected end of input).
    const std::size_t offending = position == 0 ? 0 : position - 1;
    if (error.id == kNumberOverflowId) {
      const std::size_t token_start =
          offending + 1 >= last_token.size() ? offending + 1 - last_token.size() : 0;
      return reject(child_path(), "number " + shorten(last_token) +
                                      " is beyond the range of a double (at " +
                                      line_and_column(text_, token_start) + ")");
    }
    return reject(line_and_column(text_, offending), parse_error_text(error.what()));
  }

  Json& root() { return root_; }
  const std::optional<SceneError>& error() const { return error_; }

 private:
  struct Frame {
    Json* value;                           // the open object or array
    std::string path;                      // its JSON path
    std::string pending_key;               // objects: the key whose value comes next
    std::unordered_set<std::string> keys;  // objects: keys seen so far, to find duplicates
  };

  std::string child_path() const {
    if (frames_.empty()) return "";
    const Frame& frame = frames_.back();
    return frame.value->is_array() ? index_path(frame.path, frame.value->size())
                                   : key_path(frame.path, frame.pending_key);
  }

  Json* place(Json&& value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& parent = frames_.back();
    if (parent.value->is_array()) {
      parent.value->push_back(std::move(value));
      return &parent.value->back();
    }
    // Append directly: ordered_map's own insertion searches linearly, which would make an object
    // with many keys quadratic; key() has already ruled out duplicates.
    auto& members =
        static_cast<Json::object_t::Container&>(parent.value->get_ref<Json::object_t&>());
    members.emplace_back(parent.pending_key, std::move(value));
    return &members.back().second;
  }

  bool add(Json&& value) {
    place(std::move(value));
    return true;
  }

  bool open(Json&& container) {
    std::string path = child_path();
    if (frames_.size() >= kMaxNestingDepth) {
      return reject(path, "nested more than " + std::to_string(kMaxNestingDepth) +
                              " levels deep; a scene needs at most 6");
    }
    Json* slot = place(std::move(container));
    frames_.push_back(Frame{slot, std::move(path), {}, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  bool reject(std::string location, std::string message) {
    error_.emplace(source_, std::move(location), std::move(message));
    return false;  // tells nlohmann to stop parsing
  }

  std::string_view text_;
  const std::string& source_;
  Json root_;
  std::vector<Frame> frames_;
  std::optional<SceneError> error_;
};

}  // namespace

Json parse_json_document(std::string_view text, const std::string& source) {
  DocumentBuilder builder(text, source);
  const bool complete = Json::sax_parse(text.data(), text.data() + text.size(), &builder,
                                        Json::input_format_t::json, /*strict=*/true,
                                        /*ignore_comments=*/false);
  if (builder.error()) throw *builder.error();
  if (!complete) throw SceneError(source, "", "the JSON text could not be parsed");
  return std::move(builder.root());
}

std::string line_and_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t last_newline = before.rfind('\n');
  const std::string_view line_text =
      last_newline == std::string_view::npos ? before : before.substr(last_newline + 1);
  const std::size_t column =
      1 + static_cast<std::size_t>(std::count_if(line_text.begin(), line_text.end(),
                                                 [](char c) { return !is_utf8_continuation(c); }));
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string key_path(std::string_view parent, std::string_view key) {
  // Escaped like a JSON string, minus the quotes, so a key holding a newline stays on one line.
  std::string shown = quoted_text(key);
  shown = shown.substr(1, shown.size() - 2);
  return parent.empty() ? shown : std::string(parent) + "." + shown;
}

std::string index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

}  // namespace cgw::scene_io
