#pragma once
// The one exception the parser throws. Its message is complete
// ("file:line: type 'name': what is wrong"); only programs' main() print it.
#include "rad/error.h"

namespace parser {

class SceneError : public rad::FormatError {
 public:
  using rad::FormatError::FormatError;
};

}  // namespace parser
