#pragma once
// The text of a Boost.Program_options error, safe for any user input.
//
// Why not e.what(): boost 1.74 fills a message template by replacing each "%name%" token with
// its value until none is left (error_with_option_name::replace_token). A value that itself
// contains the token, e.g. an option spelled `--a%canonical_option%b` or a config key
// `x%canonical_option%`, is re-inserted forever: lpctl hung instead of refusing the input (found
// by fuzz_config). optionErrorText() fills the template from values with every '%' masked and
// unmasks the finished text, so user text appears verbatim and filling always ends.
#include <string>

#include <boost/program_options/errors.hpp>

namespace app {

std::string optionErrorText(const boost::program_options::error& e);

}  // namespace app
