#pragma once
// Errors that reach the user.
//
// Every failure caused by what a user handed us (a file, a flag, a size) is thrown as
// baryviz::InputError with a message that fits on one line and names the culprit
// ("mesh.obj:12: vertex index 40 out of range (mesh has 31 vertices)"). The command-line
// tool prints it as "baryviz: error: <message>" and exits with status 2; library users
// catch it like any std::runtime_error.
#include <stdexcept>
#include <string>

namespace baryviz {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace baryviz
