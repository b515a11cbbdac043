// The names of the decision procedures' closed types: one table each, both directions.
#include "proofs/enum_names.hpp"
#include "proofs/solve.hpp"

namespace stabgeom::proofs::solve {
namespace {

constexpr NameTable<Answer, 6> kAnswerNames{{{Answer::unsat, "unsat"},
                                             {Answer::sat, "sat"},
                                             {Answer::bad_model, "bad-model"},
                                             {Answer::exists, "exists"},
                                             {Answer::unknown, "unknown"},
                                             {Answer::unsupported, "unsupported"}}};
constexpr NameTable<Encoding, 2> kEncodingNames{{{Encoding::lienard_chipart, "lienard-chipart"}, {Encoding::routh, "routh"}}};

}  // namespace

std::string_view to_string(Encoding e) { return name_in(kEncodingNames, e); }
std::optional<Encoding> encoding_named(std::string_view name) { return value_in(kEncodingNames, name); }
std::string_view to_string(Answer a) { return name_in(kAnswerNames, a); }
std::optional<Answer> answer_named(std::string_view name) { return value_in(kAnswerNames, name); }

}  // namespace stabgeom::proofs::solve
