#include "core/error.h"

#include <sstream>

namespace tg {

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace tg
