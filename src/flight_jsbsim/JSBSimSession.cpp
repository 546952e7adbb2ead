// One run of JSBSim: the process, its temporary root, and the exchange over its socket input.
#include "csc3d/flight_jsbsim/JSBSimSession.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef CSC3D_JSBSIM_EXECUTABLE
#define CSC3D_JSBSIM_EXECUTABLE "JSBSim"
#endif
#ifndef CSC3D_JSBSIM_AIRCRAFT_ROOT
#define CSC3D_JSBSIM_AIRCRAFT_ROOT ""
#endif

namespace fs = std::filesystem;

namespace csc3d
{
    namespace
    {
        /** What JSBSim prints after each reply. */
        const std::string kPrompt = "JSBSim> ";

        std::string fromEnvironment(const char *name)
        {
            const char *v = std::getenv(name);
            return v ? std::string(v) : std::string();
        }

        /** \e name found on the PATH (or itself, when it names a path). */
        std::string onPath(const std::string &name)
        {
            if (name.find('/') != std::string::npos)
                return name;
            std::istringstream path(fromEnvironment("PATH"));
            for (std::string dir; std::getline(path, dir, ':');)
                if (!dir.empty() && ::access((dir + "/" + name).c_str(), X_OK) == 0)
                    return dir + "/" + name;
            return name;
        }

        /** A free TCP port on the loopback interface. */
        int freePort()
        {
            const int s = ::socket(AF_INET, SOCK_STREAM, 0);
            sockaddr_in a{};
            a.sin_family = AF_INET;
            a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            a.sin_port = 0;
            socklen_t n = sizeof a;
            const bool ok = s >= 0 && ::bind(s, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0 &&
                            ::getsockname(s, reinterpret_cast<sockaddr *>(&a), &n) == 0;
            if (s >= 0)
                ::close(s);
            if (!ok)
                throw JSBSimError(std::string("no free port for its socket input: ") + std::strerror(errno));
            return ntohs(a.sin_port);
        }

        std::string readText(const fs::path &file)
        {
            std::ifstream in(file, std::ios::binary);
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }

        /** The initial-condition file of \e ic. */
        std::string initFile(const JSBSimInitial &ic)
        {
            std::ostringstream o;
            o << std::setprecision(17);
            o << "<?xml version=\"1.0\"?>\n<initialize name=\"csc3d\">\n"
              << "  <latitude unit=\"DEG\" type=\"geod\"> " << ic.latitude << " </latitude>\n"
              << "  <longitude unit=\"DEG\"> " << ic.longitude << " </longitude>\n"
              << "  <altitude unit=\"M\"> " << ic.altitude << " </altitude>\n"
              << "  <phi unit=\"RAD\"> " << ic.phi << " </phi>\n"
              << "  <theta unit=\"RAD\"> " << ic.theta << " </theta>\n"
              << "  <psi unit=\"RAD\"> " << ic.psi << " </psi>\n"
              << "  <vnorth unit=\"M/SEC\"> " << ic.vNorth << " </vnorth>\n"
              << "  <veast unit=\"M/SEC\"> " << ic.vEast << " </veast>\n"
              << "  <vdown unit=\"M/SEC\"> " << ic.vDown << " </vdown>\n"
              << "</initialize>\n";
            return o.str();
        }
    }  // namespace

    std::string JSBSimSetup::resolvedExecutable() const
    {
        if (!executable.empty())
            return onPath(executable);
        const std::string env = fromEnvironment("CSC3D_JSBSIM");
        if (!env.empty())
            return onPath(env);
        const std::string built = CSC3D_JSBSIM_EXECUTABLE;
        if (!built.empty() && ::access(built.c_str(), X_OK) == 0)
            return built;
        return onPath("JSBSim");
    }

    std::string JSBSimSetup::resolvedAircraftRoot() const
    {
        if (!aircraftRoot.empty())
            return aircraftRoot;
        const std::string env = fromEnvironment("CSC3D_JSBSIM_AIRCRAFT");
        return env.empty() ? std::string(CSC3D_JSBSIM_AIRCRAFT_ROOT) : env;
    }

    JSBSimSession::JSBSimSession(const JSBSimSetup &setup, const JSBSimInitial &initial)
      : rate_(setup.rate), timeout_(setup.timeout)
    {
        if (!(setup.rate >= 1.0 && setup.rate <= 10000.0))
            throw JSBSimError("the frame rate must be from 1 to 10000 Hz");
        if (!(setup.timeout > 0.0 && std::isfinite(setup.timeout)))
            throw JSBSimError("the timeout must be a positive number of seconds");
        const std::string exe = setup.resolvedExecutable();
        if (::access(exe.c_str(), X_OK) != 0)
            throw JSBSimError("no executable '" + exe + "' (scripts/install-deps.sh installs it; or set CSC3D_JSBSIM)");
        const fs::path source = fs::path(setup.resolvedAircraftRoot()) / "aircraft" / setup.aircraft / (setup.aircraft + ".xml");
        if (!fs::is_regular_file(source))
            throw JSBSimError("no aircraft file '" + source.string() + "'");
        std::string model = readText(source);
        const std::size_t end = model.rfind("</fdm_config>");
        if (end == std::string::npos)
            throw JSBSimError("'" + source.string() + "' is not a JSBSim aircraft file (no </fdm_config>)");

        std::string dir = (fs::temp_directory_path() / "csc3d-jsbsim-XXXXXX").string();
        if (!::mkdtemp(dir.data()))
            throw JSBSimError(std::string("cannot make a folder for the run: ") + std::strerror(errno));
        dir_ = dir;
        const fs::path folder = fs::path(dir_) / "aircraft" / setup.aircraft;
        fs::create_directories(folder);
        const int port = freePort();
        model.insert(end, "  <input port=\"" + std::to_string(port) + "\"/>\n");
        std::ofstream(folder / (setup.aircraft + ".xml")) << model;
        std::ofstream(folder / "csc3d-initial.xml") << initFile(initial);

        std::vector<std::string> args = {exe,
                                         "--root=" + dir_,
                                         "--aircraft=" + setup.aircraft,
                                         "--initfile=csc3d-initial",
                                         "--suspend",
                                         "--nice=0.000001",
                                         "--nohighlight",
                                         "--simulation-rate=" + std::to_string(setup.rate)};
        for (const auto &[name, value] : initial.properties)
        {
            std::ostringstream p;
            p << "--property=" << name << "=" << std::setprecision(17) << value;
            args.push_back(p.str());
        }
        const std::string log = dir_ + "/jsbsim.log";
        pid_ = ::fork();
        if (pid_ < 0)
            throw JSBSimError(std::string("cannot start it: ") + std::strerror(errno));
        if (pid_ == 0)
        {
            ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // the run ends with this process, however it ends
            const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0)
            {
                ::dup2(fd, 1);
                ::dup2(fd, 2);
            }
            std::vector<char *> argv;
            for (std::string &a : args)
                argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(exe.c_str(), argv.data());
            std::fprintf(stderr, "cannot run %s: %s\n", exe.c_str(), std::strerror(errno));
            ::_exit(127);
        }

        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
        while (true)
        {
            int status = 0;
            if (::waitpid(pid_, &status, WNOHANG) == pid_)
            {
                pid_ = -1;
                throw JSBSimError("it stopped before it answered, saying: " + logTail());
            }
            const int s = ::socket(AF_INET, SOCK_STREAM, 0);
            sockaddr_in a{};
            a.sin_family = AF_INET;
            a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
            a.sin_port = htons(static_cast<std::uint16_t>(port));
            if (s >= 0 && ::connect(s, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0)
            {
                socket_ = s;
                break;
            }
            if (s >= 0)
                ::close(s);
            if (std::chrono::steady_clock::now() > deadline)
                throw JSBSimError("it did not open its socket within " + std::to_string(timeout_) + " s; it said: " + logTail());
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        const int one = 1;
        ::setsockopt(socket_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        replies(1, "its greeting");
        time_ = get({"simulation/sim-time-sec"}).front();
    }

    JSBSimSession::~JSBSimSession()
    {
        if (socket_ >= 0)
            ::close(socket_);
        if (pid_ > 0)
        {
            ::kill(pid_, SIGTERM);
            int status = 0;
            ::waitpid(pid_, &status, 0);
        }
        std::error_code ignored;
        if (!dir_.empty())
            fs::remove_all(dir_, ignored);
    }

    std::string JSBSimSession::logTail() const
    {
        std::string text = readText(fs::path(dir_) / "jsbsim.log");
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
            text.pop_back();
        std::size_t from = text.size();
        for (int lines = 0; lines < 3 && from > 0; ++lines)
            from = text.rfind('\n', from - 1) == std::string::npos ? 0 : text.rfind('\n', from - 1);
        std::string tail = text.substr(from);
        std::replace(tail.begin(), tail.end(), '\n', ' ');
        return tail.empty() ? "nothing" : "'" + tail.substr(tail.find_first_not_of(' ')) + "'";
    }

    void JSBSimSession::send(const std::string &text)
    {
        std::size_t sent = 0;
        while (sent < text.size())
        {
            const ssize_t n = ::send(socket_, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
            if (n <= 0)
                throw JSBSimError("the run stopped (its socket closed)");
            sent += static_cast<std::size_t>(n);
        }
    }

    std::vector<std::string> JSBSimSession::replies(std::size_t count, const std::string &what)
    {
        std::vector<std::string> out;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
        while (out.size() < count)
        {
            const std::size_t at = buffer_.find(kPrompt);
            if (at != std::string::npos)
            {
                out.push_back(buffer_.substr(0, at));
                buffer_.erase(0, at + kPrompt.size());
                continue;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            pollfd p{socket_, POLLIN, 0};
            if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0)
                throw JSBSimError("no answer to " + what + " within " + std::to_string(timeout_) + " s");
            char chunk[65536];
            const ssize_t n = ::recv(socket_, chunk, sizeof chunk, 0);
            if (n <= 0)
                throw JSBSimError("the run stopped while answering " + what + "; it said: " + logTail());
            buffer_.append(chunk, static_cast<std::size_t>(n));
            const int one = 1;  // answer at once: JSBSim sends each reply and its prompt apart
            ::setsockopt(socket_, IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
        }
        return out;
    }

    void JSBSimSession::checkKnown(const std::string &name)
    {
        if (std::find(known_.begin(), known_.end(), name) != known_.end())
            return;
        if (name.empty() || name.find_first_of(" \t\r\n") != std::string::npos)
            throw JSBSimError("'" + name + "' is not a property name");
        send("get " + name + "\r\n");
        const std::string r = replies(1, "'get " + name + "'").front();
        if (r.find(name + " =") == std::string::npos)
            throw JSBSimError("the property '" + name + "' is not known to the aircraft (JSBSim: " +
                              r.substr(0, r.find_first_of("\r\n")) + ")");
        known_.push_back(name);
    }

    void JSBSimSession::set(const std::vector<std::string> &names, const std::vector<double> &values)
    {
        if (names.size() != values.size())
            throw JSBSimError("set: " + std::to_string(names.size()) + " names and " + std::to_string(values.size()) +
                              " values");
        std::ostringstream o;
        o << std::setprecision(17);
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            checkKnown(names[i]);
            if (!std::isfinite(values[i]))
                throw JSBSimError("set: the value of '" + names[i] + "' is not finite");
            o << "set " << names[i] << " " << values[i] << "\r\n";
        }
        send(o.str());
        for (const std::string &r : replies(names.size(), "set"))
            if (r.find("set successful") == std::string::npos)
                throw JSBSimError("set: " + r.substr(0, r.find_first_of("\r\n")));
    }

    void JSBSimSession::iterate()
    {
        send("iterate 1\r\n");
        const std::string r = replies(1, "'iterate 1'").front();
        if (r.find("Iterations performed") == std::string::npos)
            throw JSBSimError("iterate: " + r.substr(0, r.find_first_of("\r\n")));
        // JSBSim answers the iterate before it runs the frame: wait for the frame's clock, so that
        // what is asked next is read once the frame is done, whatever the timing
        const double next = time_ + 1.0 / rate_;
        do
            time_ = get({"simulation/sim-time-sec"}).front();
        while (time_ < next - 0.5 / rate_);
    }

    std::vector<double> JSBSimSession::get(const std::vector<std::string> &names)
    {
        std::string request;
        for (const std::string &n : names)
        {
            checkKnown(n);
            request += "get " + n + "\r\n";
        }
        send(request);
        const std::vector<std::string> r = replies(names.size(), "get");
        std::vector<double> out(names.size());
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            const std::size_t eq = r[i].find('=');
            char *endp = nullptr;
            const double v = eq == std::string::npos ? NAN : std::strtod(r[i].c_str() + eq + 1, &endp);
            if (!std::isfinite(v))
                throw JSBSimError("get " + names[i] + ": not a number (" + r[i].substr(0, r[i].find_first_of("\r\n")) + ")");
            out[i] = v;
        }
        return out;
    }
}  // namespace csc3d
