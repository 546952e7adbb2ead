// Internal to csc3d::report: the plain-text table every table of the reports is written with.
#ifndef CSC3D_SRC_REPORT_TEXT_TABLE_H
#define CSC3D_SRC_REPORT_TEXT_TABLE_H

#include <algorithm>
#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace csc3d
{
    namespace report_detail
    {
        /** A plain-text table: columns left- or right-aligned, widths from the contents. */
        class Table
        {
        public:
            explicit Table(std::vector<std::pair<std::string, bool>> columns) : columns_(std::move(columns)) {}
            void row(std::vector<std::string> cells)
            {
                cells.resize(columns_.size());
                rows_.push_back(std::move(cells));
            }
            void rule() { rows_.emplace_back(); }
            void print(std::ostream &out) const
            {
                std::vector<std::size_t> width(columns_.size());
                for (std::size_t c = 0; c < columns_.size(); ++c)
                {
                    width[c] = columns_[c].first.size();
                    for (const auto &r : rows_)
                        if (!r.empty())
                            width[c] = std::max(width[c], r[c].size());
                }
                auto line = [&](const std::vector<std::string> &cells) {
                    std::string s;
                    for (std::size_t c = 0; c < columns_.size(); ++c)
                    {
                        const std::string &t = cells[c];
                        const std::string pad(width[c] - std::min(width[c], t.size()), ' ');
                        if (c > 0)
                            s += "  ";
                        s += columns_[c].second ? pad + t : t + pad;
                    }
                    while (!s.empty() && s.back() == ' ')
                        s.pop_back();
                    out << s << '\n';
                };
                std::vector<std::string> head;
                for (const auto &c : columns_)
                    head.push_back(c.first);
                line(head);
                std::size_t total = 0;
                for (std::size_t w : width)
                    total += w;
                total += 2 * (columns_.size() - 1);
                for (const auto &r : rows_)
                {
                    if (r.empty())
                        out << std::string(total, '-') << '\n';
                    else
                        line(r);
                }
            }

        private:
            std::vector<std::pair<std::string, bool>> columns_;
            std::vector<std::vector<std::string>> rows_;
        };
    }  // namespace report_detail
}  // namespace csc3d

#endif
