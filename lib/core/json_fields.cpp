#include "core/json_fields.h"

#include <algorithm>

namespace tg {

void refuse_unknown_keys(const JsonView& view, std::initializer_list<const char*> known) {
  if (!view.json().is_object()) view.fail("must be a JSON object");
  for (const auto& item : view.json().items()) {
    const bool is_known =
        std::any_of(known.begin(), known.end(), [&](const char* key) { return item.key() == key; });
    if (!is_known) view.fail("unknown field \"" + item.key() + "\"");
  }
}

}  // namespace tg
