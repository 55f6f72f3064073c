#include "input/input_error.hpp"

#include "input/one_line.hpp"

namespace amoeba {

InputError::InputError(const std::string& message) : std::runtime_error(one_line(message)) {}

}  // namespace amoeba
