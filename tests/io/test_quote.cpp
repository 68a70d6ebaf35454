// io::quote: user input echoed into a message stays one line of sensible length.
#include <catch2/catch.hpp>

#include <string>

#include "granvisc/io/quote.hpp"

using granvisc::io::quote;
using granvisc::io::shown;

TEST_CASE("quote: control characters are escaped, so a message stays one line", "[io]") {
    CHECK(quote("1 2\n3") == "'1 2\\n3'");
    CHECK(quote("a\tb\rc") == "'a\\tb\\rc'");
    CHECK(quote(std::string("x\0y", 3)) == "'x\\x00y'");
    CHECK(quote("\x7f") == "'\\x7f'");
    CHECK(shown("plain") == "plain");
    for (char c = 1; c < 0x20; ++c) CHECK(quote(std::string(5, c)).find(c) == std::string::npos);
}

TEST_CASE("quote: long input is cut, and its length said", "[io]") {
    const std::string huge(1000000, '[');
    const std::string q = quote(huge);
    CHECK(q.size() < 100);
    CHECK(q.find("(1000000 characters)") != std::string::npos);
    CHECK(quote(std::string(60, 'a')) == "'" + std::string(60, 'a') + "'");  // exactly the limit: whole
    CHECK(quote(std::string(61, 'a'), 60).find("(61 characters)") != std::string::npos);
}
