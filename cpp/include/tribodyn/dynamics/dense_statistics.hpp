#pragma once
// Running extremes and integrals of functions of the state (t, q, v), taken from an integration's dense
// output (Integrator::run's StepObserver) instead of from output samples: they converge with the
// integrator's tolerance and do not depend on how often the trajectory is sampled.
//
// The steps' polynomials are kept over one segment, the interval between two restarts (breakpoints or
// roots: the only places where the right-hand side, and so the quantities, may jump), and the segment is
// processed when it ends (or after `max_segment_steps` steps, as two panels of one smooth interval):
//  - integrals: adaptive Gauss-Kronrod over the segment (split at the known kinks, set_breaks), every
//    channel of the group to error <= rtol * integral of |f|: per panel the 3/7-point rule first, accepted
//    if |K7 - G3| (the 3-point value's error, an upper estimate of the 7-point value's) meets the tolerance
//    (a smooth piece: 7 evaluations), else the 7/15-point rule with QUADPACK's error estimate (|K15 - G7|
//    scaled by the integrand's variation) and bisection, at most 3 bisections deep (kinks and cusps,
//    e.g. a clamped friction law or a film formula at vanishing load, are not chased further); the accepted
//    estimates, pessimistic for such integrands, are summed and reported (integral_error);
//  - extremes, per step piece [a, b] at the nodes a, (a + b)/2, b (at a segment's ends moved inside by
//    e = max(1e-6 (b - a), 64 eps |t|), so that a quantity with a jump there is taken on the segment's side):
//      * RateRoots: the node values, and every sign change of the rate channel (the quantity's time
//        derivative) between nodes, located by regula falsi (Illinois);
//      * AtSteps: the node values, and the vertex of the parabola through them when the middle node is
//        the extreme one.
//    A root or vertex is not refined when no value near it can leave the extremes found so far: the value
//    at a rate root lies within max(|r0|, |r1|) (t1 - t0) of the node's, a vertex value within the nodes'
//    spread or the parabola's rise of the middle node; with 4 times that margin still inside [min, max], the
//    refinement could not change them (the same extremes at a fraction of the evaluations).
//    Non-finite values (e.g. a film where no tooth pair is loaded) are ignored by the extremes; an integral
//    of a non-finite value is NaN.
// A group is evaluated at the step nodes only if it has extreme channels and at the quadrature nodes only
// if it has integral channels: put cheap quantities and expensive ones in separate groups.
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "tribodyn/dynamics/integrator.hpp"

namespace tribodyn::dynamics {

class DenseStatistics {
public:
    /// Fills out[0 .. channels-1] of one group at (t, q, v) (q, v: full n_dof vectors).
    using Function = std::function<void(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out)>;
    enum class Extremes { None, AtSteps, RateRoots };
    struct Channel {
        Extremes extremes = Extremes::None;
        bool integral = false;
        int rate = -1;  ///< RateRoots: index (within the group) of the channel holding the time derivative
    };

    explicit DenseStatistics(double integral_rtol = 1e-6, int max_segment_steps = 512);

    /// Adds a group of channels evaluated together; returns the index of its first channel (channels are
    /// numbered across groups in the order added). InputError for an invalid rate index.
    int add_group(Function f, std::vector<Channel> channels);

    /// Times inside segments where integrands have kinks known in advance (e.g. a sliding speed |u1 - u2|
    /// reversing at the pitch point): next_break(t) returns the first one after t (infinity if none). The
    /// quadrature splits there instead of refining around them.
    void set_breaks(std::function<double(double)> next_break) { next_break_ = std::move(next_break); }

    /// Switches a group (by the first channel add_group returned) on or off: an inactive group is not
    /// evaluated and its statistics stay as they are (e.g. only the means while a fixed point iterates).
    void set_active(int first_channel, bool active);
    /// Bisections of a segment allowed to the quadrature (default 3; beyond, the panel is accepted and its
    /// error estimate summed).
    void set_max_depth(int depth) { max_depth_ = depth; }

    /// Forgets everything observed (the groups stay).
    void reset();
    /// Takes one step piece (Integrator::run's observer: [&](const DenseOutput& d) { stats.observe(d); }).
    void observe(const DenseOutput& d);

    double min(int channel) const { return min_.at(channel); }  ///< NaN if no finite value was seen
    double max(int channel) const { return max_.at(channel); }
    double integral(int channel) const { return integral_.at(channel); }
    double integral_error(int channel) const { return error_.at(channel); }  ///< sum of the estimates
    double duration() const { return duration_; }                   ///< length of the pieces seen [s]
    double mean(int channel) const { return integral(channel) / duration_; }
    int channels() const { return static_cast<int>(min_.size()); }
    long evaluations() const { return evaluations_; }                ///< group evaluations so far

private:
    struct Group {
        Function f;
        std::vector<Channel> channels;
        int first = 0;
        bool extremes = false, integral = false, active = true;
    };
    void process_segment(bool starts, bool ends);
    void evaluate(const Group& g, double t, double* out);
    void include(int channel, double value);
    void step_extremes(const Group& g, double ta, double tb);
    void locate_rate_root(const Group& g, int c, double t0, double r0, double t1, double r1);
    void integrate(const Group& g, double a, double b, double* resabs_scale, int depth);
    void kronrod(const Group& g, double a, double b, int points, Eigen::VectorXd& k, Eigen::VectorXd& err,
                 Eigen::VectorXd& absf);

    std::function<double(double)> next_break_;
    int max_depth_ = 3;
    double rtol_;
    int max_steps_;
    std::vector<Group> groups_;
    std::vector<double> min_, max_, integral_, error_;
    double duration_ = 0.0;
    long evaluations_ = 0;
    std::vector<StepPolynomial> segment_;  // the current segment's steps
    bool segment_starts_ = true;           // the pending segment starts at a restart
    Eigen::VectorXd q_, v_, work_;
    Eigen::VectorXd shared_;  // a group's values at shared_t_, the end of the step just processed
    double shared_t_ = 0.0;
    double piece_ = 0.0;  // length of the piece being integrated (between breaks)
};

}  // namespace tribodyn::dynamics
