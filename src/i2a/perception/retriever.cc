#include "i2a/perception/retriever.h"

#include <algorithm>

namespace i2a::perception {

std::vector<std::vector<double>> Retriever::Similarity(const std::vector<Crop>& a,
                                                       const std::vector<Crop>& b) const {
  std::vector<std::vector<double>> s;
  for (const Crop& row : a) s.push_back(Scores(b, Query::Image(row)));
  return s;
}

std::vector<std::vector<double>> Retriever::TextScores(
    const std::vector<Crop>& crops, const std::vector<std::string>& texts) const {
  std::vector<std::vector<double>> s;
  for (const std::string& text : texts) s.push_back(Scores(crops, Query::Text(text)));
  return s;
}

int Retrieve(const Retriever& retriever, const std::vector<Crop>& crops, const Query& query,
             const std::vector<int>& excluded) {
  if (crops.empty()) throw NoMatch("there are no objects to choose from");
  return BestMatch(retriever.Scores(crops, query), query, excluded);
}

int BestMatch(const std::vector<double>& scores, const Query& query,
              const std::vector<int>& excluded) {
  if (scores.empty()) throw NoMatch("there are no objects to choose from");
  int best = -1;
  for (int i = 0; i < static_cast<int>(scores.size()); ++i) {
    if (std::find(excluded.begin(), excluded.end(), i) != excluded.end()) continue;
    if (scores[i] > 0 && (best < 0 || scores[i] > scores[best])) best = i;
  }
  if (best < 0) {
    std::string what = query.is_text() ? "'" + query.text + "'" : "the query image";
    bool all_taken = excluded.size() >= scores.size();
    throw NoMatch(all_taken ? "every object is already taken" : "no object matches " + what);
  }
  return best;
}

}  // namespace i2a::perception
