#ifndef CSC3D_SRC_CLI_ARGUMENTS_H
#define CSC3D_SRC_CLI_ARGUMENTS_H

#include "csc3d/core/Configuration.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"

#include "Limits.h"

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace csc3d::cli
{
    /** \brief A bad command line: which argument is wrong and what is wrong with it.
        The program reports it as one line "csc3d: <argument>: <message>" and exits with 2. */
    class ArgumentError : public std::runtime_error
    {
    public:
        /** \brief An error in \e argument (an option such as "--start", or a subcommand name)
            described by \e message. */
        ArgumentError(std::string argument, std::string message);

        /** \brief The argument at fault, e.g. "--start". */
        const std::string &argument() const { return argument_; }
        /** \brief What is wrong with it, e.g. "direction is zero". */
        const std::string &message() const { return message_; }

    private:
        std::string argument_;
        std::string message_;
    };

    /** \brief The words of a subcommand's command line, sorted by what they are. */
    struct OptionWords
    {
        /** \brief The flags given (options without a value, e.g. "--json"). */
        std::set<std::string> flags;
        /** \brief The value of each valued option given, by its name ("--start"). */
        std::map<std::string, std::string> values;
        /** \brief The other words, in order (a file name). */
        std::vector<std::string> positional;
    };

    /** \brief True when "--help" or "-h" is one of \e args. */
    bool helpRequested(const std::vector<std::string> &args);

    /** \brief Sorts \e args into flags, valued options and other words. A valued option takes
        its value as the next word ("--start 0,0,0,1,0,0") or after '=' ("--start=0,..."); a
        word that does not start with '-' (and "-" itself) is positional.
        \param args the words after the subcommand's name.
        \param flags the options that take no value.
        \param valued the options that take one.
        \param allowPositional false when the subcommand takes no other words.
        \throws ArgumentError naming the word at fault: an unknown option, a flag with a value,
        a valued option without one, an option given twice, a positional word when none is
        allowed ("unexpected argument"). */
    OptionWords splitOptions(const std::vector<std::string> &args, const std::set<std::string> &flags,
                             const std::set<std::string> &valued, bool allowPositional);

    /** \brief The path family named \e text (--family of "csc3d solve" and "csc3d plan":
        csc, dubins-airplane, shortest-flyable; csc3d::pathFamilyFromName()).
        \throws ArgumentError naming "--family" for another name, listing the valid ones. */
    PathFamily parseFamily(const std::string &text);

    /** \brief Parses one decimal number strictly: the whole of \e text must be consumed, no
        leading or trailing blanks, no hexadecimal, and the value must be finite ("nan", "inf"
        and overflowing values are rejected).
        \param text the number as written.
        \param argument the option the number belongs to, used in the error.
        \throws ArgumentError naming \e argument if \e text is not such a number. */
    double parseNumber(const std::string &text, const std::string &argument);

    /** \brief Parses a comma-separated list of exactly \e count numbers (see parseNumber()),
        e.g. "0,0,100,1,0,0". Empty items ("1,,2", a trailing comma) are errors.
        \param text the list as written.
        \param count how many numbers are expected.
        \param argument the option the list belongs to, used in the error.
        \param what a short description of the expected list for the error, e.g. "X,Y,Z,VX,VY,VZ".
        \throws ArgumentError naming \e argument if the list is malformed or has the wrong length. */
    std::vector<double> parseNumberList(const std::string &text, std::size_t count, const std::string &argument,
                                        const std::string &what);

    /** \brief Parses a configuration "X,Y,Z,VX,VY,VZ": position and a direction of flight that
        need not be unit length (it is normalised).
        \throws ArgumentError naming \e argument if the list is malformed, or if the direction is
        zero (the message of the core's std::invalid_argument is passed on). */
    Configuration parseConfiguration(const std::string &text, const std::string &argument);

    /** \brief The message of a library exception \e e as one line (line breaks as spaces;
        "invalid value" when empty): what an ArgumentError says when the core refuses a value. */
    std::string coreMessage(const std::exception &e);

    /** \brief Parses a sample count: a plain decimal integer N >= 2 (at most maxSamples).
        \throws ArgumentError naming \e argument otherwise. */
    std::size_t parseSampleCount(const std::string &text, const std::string &argument);

    /** \brief One subcommand as the program's usage lists it. */
    struct CommandSummary
    {
        /** \brief The word that selects it ("solve"). */
        const char *name;
        /** \brief What it does, in a few words. */
        const char *summary;
    };

    /** \brief The usage text of the program (for "csc3d --help"), listing \e commands in
        their order. */
    std::string programUsage(const std::vector<CommandSummary> &commands);
}  // namespace csc3d::cli

#endif
