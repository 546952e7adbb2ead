#ifndef CSC3D_FLIGHT_JSBSIM_JSBSIM_SESSION_H
#define CSC3D_FLIGHT_JSBSIM_JSBSIM_SESSION_H

/** \file
    \brief One run of JSBSim's standalone executable, stepped frame by frame through its socket
    input (docs/fly6dof.md section 2). Part of csc3d::flight_jsbsim. */

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace csc3d
{
    /** \brief What went wrong with JSBSim, and where: a missing executable or aircraft file, an
        aircraft that JSBSim refuses, a property it does not know, a run that stops answering. */
    class JSBSimError : public std::runtime_error
    {
    public:
        /** \brief The error \e what. */
        explicit JSBSimError(const std::string &what) : std::runtime_error("JSBSim: " + what) {}
    };

    /** \brief Where JSBSim and the aircraft are, and how a run is stepped. */
    struct JSBSimSetup
    {
        /** \brief The JSBSim executable: this path, else $CSC3D_JSBSIM, else the one the build
            found (scripts/install-deps.sh provides it), else "JSBSim" on the PATH. */
        std::string executable;
        /** \brief The folder holding the aircraft's folder (aircraft/<name>/<name>.xml): this
            path, else $CSC3D_JSBSIM_AIRCRAFT, else the project's own (the Aerosonde). */
        std::string aircraftRoot;
        /** \brief The aircraft's name (its folder and file). */
        std::string aircraft{"aerosonde"};
        /** \brief JSBSim's frame rate, Hz. */
        double rate{100.0};
        /** \brief The longest wait for JSBSim to start or to answer, seconds. */
        double timeout{20.0};

        /** \brief The executable this setup runs (the rules of \e executable). */
        std::string resolvedExecutable() const;
        /** \brief The aircraft root this setup reads (the rules of \e aircraftRoot). */
        std::string resolvedAircraftRoot() const;
    };

    /** \brief An initial condition of a run, in JSBSim's terms: position on the Earth (a run
        starts at a fixed latitude and longitude; heights are above sea level), attitude, the
        velocity over the ground, and properties set before the run starts (the wind, the
        first commands). */
    struct JSBSimInitial
    {
        /** \brief Geodetic latitude and longitude, degrees. */
        double latitude{47.3769}, longitude{8.5417};
        /** \brief Height above sea level, metres. */
        double altitude{100.0};
        /** \brief Euler angles, radians: roll phi, pitch theta, true heading psi (from north,
            clockwise). */
        double phi{0.0}, theta{0.0}, psi{0.0};
        /** \brief Velocity over the ground, m/s: north, east, down. */
        double vNorth{15.0}, vEast{0.0}, vDown{0.0};
        /** \brief Properties and their values, set before the first frame. */
        std::vector<std::pair<std::string, double>> properties;
    };

    /** \brief A run of JSBSim: the executable started on a copy of the aircraft with a socket
        input added, held after initialisation, then stepped one frame at a time. Each step's
        commands are set before the frame and its properties read after it, so a run is as
        deterministic as JSBSim itself. The run ends with the object (the process is stopped).
        Properties are checked once, by name, when first used: an unknown one is a JSBSimError
        that names it. */
    class JSBSimSession
    {
    public:
        /** \brief Starts JSBSim on \e setup's aircraft at \e initial, its frame at setup.rate.
            \throws JSBSimError naming what is missing or what JSBSim said: no executable, no
            aircraft file, an aircraft or initial condition it refuses, no answer within the
            timeout. */
        JSBSimSession(const JSBSimSetup &setup, const JSBSimInitial &initial);
        /** \brief Stops the run. */
        ~JSBSimSession();
        JSBSimSession(const JSBSimSession &) = delete;
        JSBSimSession &operator=(const JSBSimSession &) = delete;

        /** \brief Sets each of \e names to the value of \e values at the same index, now.
            \throws JSBSimError on an unknown property or a run that stopped. */
        void set(const std::vector<std::string> &names, const std::vector<double> &values);
        /** \brief Runs one frame, and returns once JSBSim's clock shows it (JSBSim answers the
            command before the frame is run). */
        void iterate();
        /** \brief The values of \e names now, in order (JSBSim gives six significant digits).
            \throws JSBSimError on an unknown property or a run that stopped. */
        std::vector<double> get(const std::vector<std::string> &names);
        /** \brief The frame length, seconds. */
        double dt() const { return 1.0 / rate_; }

    private:
        void send(const std::string &text);
        std::vector<std::string> replies(std::size_t count, const std::string &what);
        void checkKnown(const std::string &name);
        std::string logTail() const;

        double rate_{100.0};
        double timeout_{20.0};
        double time_{0.0};  // JSBSim's clock after the last frame
        std::string dir_;    // the temporary root of the run
        int pid_{-1};
        int socket_{-1};
        std::string buffer_;
        std::vector<std::string> known_;
    };
}  // namespace csc3d

#endif
