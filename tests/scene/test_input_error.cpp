// The one way messages echo user text: printable() / quote() keep it to one line of plain ASCII,
// and InputError applies the same to the file name and any control character left over.
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace segman;

TEST_CASE("printable escapes everything but printable ASCII", "[scene][input-error]") {
  CHECK(printable("wall_a 2") == "wall_a 2");
  CHECK(printable("a\nb") == "a\\nb");
  CHECK(printable("a\r\n\tb") == "a\\r\\n\\tb");
  CHECK(printable("back\\slash 'quote'") == "back\\\\slash \\'quote\\'");
  CHECK(printable(std::string("nul\0byte", 8)) == "nul\\x00byte");
  CHECK(printable("\x1b[31m") == "\\x1b[31m");
  CHECK(printable("\x7f") == "\\x7f");
  CHECK(printable("\xc3\xa9t\xc3\xa9") == "\\xc3\\xa9t\\xc3\\xa9");  // UTF-8 "été"
  CHECK(quote("o\nbj") == "'o\\nbj'");
}

TEST_CASE("printable cuts long values and says how long they were", "[scene][input-error]") {
  CHECK(printable(std::string(80, 'x')) == std::string(80, 'x'));
  CHECK(printable(std::string(81, 'x')) == std::string(80, 'x') + "... (81 bytes)");
  CHECK(printable(std::string(100000, 'x'), 10) == std::string(10, 'x') + "... (100000 bytes)");
  // An escape is never cut in half: 9 characters, then "\n" would make 11 > 10.
  CHECK(printable(std::string(9, 'x') + "\n", 10) == std::string(9, 'x') + "... (10 bytes)");
  CHECK(quote(std::string(5, 'y'), 3) == "'yyy... (5 bytes)'");
}

TEST_CASE("InputError is one line whatever its parts hold", "[scene][input-error]") {
  CHECK(std::string(InputError("scene.json", "walls[0].name", "empty name").what()) ==
        "scene.json: walls[0].name: empty name");
  CHECK(std::string(InputError("a\nb.json", "", "no such file").what()) ==
        "a\\nb.json: no such file");
  CHECK(std::string(InputError("f", "x\ny", "bad\r\nvalue").what()) == "f: x\\ny: bad\\r\\nvalue");
  CHECK(one_line("it's \"fine\"\n") == "it's \"fine\"\\n");
}
