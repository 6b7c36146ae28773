// JSON text -> a document tree in one linear pass, with the checks a scene
// file needs that nlohmann-json does not make: a nesting limit, rejection of
// duplicate keys (nlohmann keeps the last one silently), and errors that name
// the file and line.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace smoothrt {

// ordered_json keeps members in file order, so user materials get indices in
// the order they are written, the first bad key in the file is the one
// reported, and a member's place in the tree tells where it is in the text
// (json_locations.h).
using SceneJson = nlohmann::ordered_json;

// Parses `text`, named `path` in messages. Throws InputError "PATH:LINE: what"
// for a syntax error ("invalid JSON (column C): ..."), a number too large for
// a double, arrays and objects nested deeper than `max_depth` levels (refused
// as the parser meets them: copying and printing a tree recurse), and a
// duplicate key (at the line of the second one). `progress`, when set, is
// called with the fraction of the text read, about every MiB.
SceneJson parse_json_document(std::string_view text, const std::string& path, int max_depth,
                              const std::function<void(double)>& progress = {});

}  // namespace smoothrt
