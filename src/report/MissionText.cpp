// The per-segment table, the comparison table and the CSV samples of a mission report.
#include "csc3d/report/MissionOutput.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    namespace
    {
        /** A number with a fixed number of decimals. */
        std::string fixed(double v, int decimals)
        {
            if (!std::isfinite(v))
                return "-";
            std::ostringstream o;
            o << std::fixed << std::setprecision(decimals) << v;
            return o.str();
        }

        /** A compute time in milliseconds: 3 significant digits at least, 2 decimals at most. */
        std::string milliseconds(double ms)
        {
            if (ms < 1.0)
                return fixed(ms, 3);
            if (ms < 10.0)
                return fixed(ms, 2);
            if (ms < 100.0)
                return fixed(ms, 1);
            return fixed(ms, 0);
        }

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

        std::string radii(const SegmentReport &s)
        {
            if (!s.ok())
                return "-";
            if (s.pieces.size() == 1)
                return fixed(s.pieces[0].r1(), 1) + " / " + fixed(s.pieces[0].r2(), 1);
            return fixed(s.minRadius(), 1) + " .. " + fixed(s.maxRadius(), 1);
        }

        std::string variantCell(const SegmentReport &s)
        {
            if (!s.ok())
                return "-";
            if (s.method == SegmentMethod::Planner)
                return std::to_string(s.pieces.size()) + (s.pieces.size() == 1 ? " piece" : " pieces");
            return variantName(s.variant);
        }

        std::string notes(const SegmentReport &s)
        {
            std::string n;
            for (const std::string &f : s.flags)
            {
                // the number of pieces is in the variant column already
                if (s.method == SegmentMethod::Planner && f.find(" piece") != std::string::npos)
                    continue;
                n += (n.empty() ? "" : "; ") + f;
            }
            if (!s.ok())
                n += std::string(n.empty() ? "" : "; ") + "no path (see below)";
            return n;
        }
    }  // namespace

    double savingPercent(double variable, double fixedLength)
    {
        if (!(fixedLength > 0.0))
            return std::numeric_limits<double>::quiet_NaN();
        return 100.0 * (fixedLength - variable) / fixedLength;
    }

    void printMissionTable(std::ostream &out, const MissionReport &report)
    {
        Table t({{"#", true},
                 {"from", false},
                 {"to", false},
                 {"method", false},
                 {"variant", false},
                 {"k", true},
                 {"radii (m)", true},
                 {"length (m)", true},
                 {"time (ms)", true},
                 {"notes", false}});
        for (const SegmentReport &s : report.segments)
            t.row({std::to_string(s.index + 1), s.from, s.to, methodName(s.method), variantCell(s),
                   s.ok() ? fixed(s.scale, s.method == SegmentMethod::WiderTurn ? 3 : 0) : "-", radii(s),
                   s.ok() ? fixed(s.length, 1) : "-", milliseconds(s.timeMs), notes(s)});
        t.rule();
        const std::size_t planned = report.segments.size() - report.failures();
        t.row({"", "total", "", "", "", "", "", fixed(report.totalLength, 1), milliseconds(report.totalTimeMs),
               std::to_string(planned) + " of " + std::to_string(report.segments.size()) + " segments planned"});
        t.print(out);
        out << "methods: " << report.count(SegmentMethod::Variant) << " variant, "
            << report.count(SegmentMethod::WiderTurn) << " wider-turn, " << report.count(SegmentMethod::Planner)
            << " planner, " << report.failures() << " failed\n";
        for (const SegmentReport &s : report.segments)
            if (!s.ok())
                out << "failed: " << s.failure << '\n';
    }

    void printComparisonTable(std::ostream &out, const MissionReport &variable, const MissionReport &fixedReport)
    {
        Table t({{"#", true},
                 {"from", false},
                 {"to", false},
                 {"variable (m)", true},
                 {"method", false},
                 {"fixed rv (m)", true},
                 {"method", false},
                 {"saving", true}});
        double sumV = 0.0, sumF = 0.0;
        std::size_t both = 0;
        const std::size_t n = std::min(variable.segments.size(), fixedReport.segments.size());
        for (std::size_t i = 0; i < n; ++i)
        {
            const SegmentReport &v = variable.segments[i], &f = fixedReport.segments[i];
            std::string saving = "-";
            if (v.ok() && f.ok())
            {
                saving = fixed(savingPercent(v.length, f.length), 1) + " %";
                sumV += v.length;
                sumF += f.length;
                ++both;
            }
            t.row({std::to_string(i + 1), v.from, v.to, v.ok() ? fixed(v.length, 1) : "-", methodName(v.method),
                   f.ok() ? fixed(f.length, 1) : "-", methodName(f.method), saving});
        }
        t.rule();
        t.row({"", "total", "", fixed(sumV, 1), "", fixed(sumF, 1), "",
               both > 0 ? fixed(savingPercent(sumV, sumF), 1) + " %" : "-"});
        t.print(out);
        if (both < n)
            out << "totals over the " << both << " of " << n << " segments planned with both radius models\n";
    }

    void writeSamplesCsv(std::ostream &out, const MissionReport &report, double spacing)
    {
        if (!(spacing > 0.0) || !std::isfinite(spacing))
            throw std::invalid_argument("writeSamplesCsv: the spacing must be finite and positive");
        out << "s,x,y,z,tx,ty,tz,segment,piece\n";
        std::ostringstream line;
        line.precision(std::numeric_limits<double>::max_digits10);
        auto write = [&](double s, const PathPoint &p, std::size_t segment, std::size_t piece) {
            line.str(std::string());
            line << s << ',' << p.position.x() << ',' << p.position.y() << ',' << p.position.z() << ','
                 << p.tangent.x() << ',' << p.tangent.y() << ',' << p.tangent.z() << ',' << segment + 1 << ','
                 << piece + 1 << '\n';
            out << line.str();
        };
        double offset = 0.0;
        bool previousPlanned = false;
        for (const SegmentReport &seg : report.segments)
        {
            if (!seg.ok())
            {
                previousPlanned = false;
                continue;
            }
            // The start, unless it is the end of the segment just written.
            std::size_t piece = 0;
            if (!previousPlanned)
                write(offset, seg.sample(0.0, &piece), seg.index, piece);
            // The multiples of the spacing strictly inside the segment, then its end.
            for (double m = std::floor(offset / spacing + 1e-9) + 1.0;; m += 1.0)
            {
                const double s = m * spacing;
                if (s >= offset + seg.length - 1e-9)
                    break;
                const PathPoint p = seg.sample(s - offset, &piece);
                write(s, p, seg.index, piece);
            }
            write(offset + seg.length, seg.sample(seg.length, &piece), seg.index, piece);
            offset += seg.length;
            previousPlanned = true;
        }
    }
}  // namespace csc3d
