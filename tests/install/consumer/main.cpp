// Counts the V3C units of a stream through the installed library: count_units FILE
#include <cstdio>
#include <v3c/parser/input_file.hpp>
#include <v3c/parser/stream_parser.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 1;
  v3c::InputFile in;
  if (!in.open(argv[1]).ok()) return 2;
  v3c::StreamParser parser(in.data(), v3c::ParseOptions{});
  if (!parser.read_header().ok()) return 3;
  v3c::SampleStreamV3cUnit unit;
  v3c::Status st;
  int units = 0;
  while (parser.next(unit, st) && st.ok()) ++units;
  std::printf("%d units\n", units);
  return st.ok() ? 0 : 3;
}
