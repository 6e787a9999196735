#include <algorithm>
#include <cctype>
#include <limits>
#include <strata/core/nearest_name.h>

namespace strata::Core
{
  namespace
  {
    std::string
    normalise(const std::string &s)
    {
      std::string out;
      bool        previous_blank = false;
      for (const char c : s)
      {
        const bool blank = std::isspace(static_cast<unsigned char>(c));
        if (blank && previous_blank)
          continue;
        out.push_back(blank ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
        previous_blank = blank;
      }
      return out;
    }
  } // namespace

  unsigned int
  edit_distance(const std::string &a_in, const std::string &b_in)
  {
    const std::string         a = normalise(a_in), b = normalise(b_in);
    std::vector<unsigned int> row(b.size() + 1);
    for (unsigned int j = 0; j <= b.size(); ++j)
      row[j] = j;
    for (unsigned int i = 1; i <= a.size(); ++i)
    {
      unsigned int diagonal = row[0];
      row[0]                = i;
      for (unsigned int j = 1; j <= b.size(); ++j)
      {
        const unsigned int above = row[j];
        row[j] =
          std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
        diagonal = above;
      }
    }
    return row[b.size()];
  }

  std::string
  nearest_name(const std::string &name, const std::vector<std::string> &candidates)
  {
    // A unique candidate that starts with the name (a truncated word) wins.
    const std::string n = normalise(name);
    std::string       prefix_match;
    unsigned int      n_prefix = 0;
    if (n.size() >= 2)
      for (const auto &c : candidates)
        if (normalise(c).rfind(n, 0) == 0)
        {
          prefix_match = c;
          ++n_prefix;
        }
    if (n_prefix == 1)
      return prefix_match;

    std::string  best;
    unsigned int best_distance = std::numeric_limits<unsigned int>::max();
    for (const auto &c : candidates)
    {
      const unsigned int d = edit_distance(name, c);
      if (d < best_distance)
      {
        best_distance = d;
        best          = c;
      }
    }
    // A third of the length, at least 2, but fewer edits than letters.
    const auto         length  = static_cast<unsigned int>(n.size());
    const unsigned int allowed = std::min(std::max(2u, length / 3), length - 1);
    return (best_distance <= allowed) ? best : std::string();
  }

  std::string
  did_you_mean(const std::string &name, const std::vector<std::string> &candidates)
  {
    const std::string best = nearest_name(name, candidates);
    return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
  }
} // namespace strata::Core
