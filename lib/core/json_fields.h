#pragma once
// Checks shared by the readers of hand-written JSON documents (scene, hand
// profile): a typo in a key must not be silently ignored.

#include <initializer_list>

#include "core/json_io.h"

namespace tg {

// InputError "file: /pointer: must be a JSON object" unless `view` is an
// object, and "file: /pointer: unknown field \"k\"" for a key not in `known`.
void refuse_unknown_keys(const JsonView& view, std::initializer_list<const char*> known);

}  // namespace tg
