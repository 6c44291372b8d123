#pragma once
// Dormand-Prince 8(5,3): the explicit embedded Runge-Kutta pair of order 8 with 5th- and
// 3rd-order error estimators and a 7th-order continuous extension.
//
// Source of the method, its coefficients and its step-size control: E. Hairer, S. P. Norsett,
// G. Wanner, "Solving Ordinary Differential Equations I", 2nd ed., Springer 1993, section II.10
// (DOP853) and II.6 (dense output); the coefficient values are those the authors publish with
// their DOP853 code. This file holds the coefficients and a stepper written for Argus; the
// stepper is private to libs/astro (namespace detail).
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace argus::astro::detail {

namespace dop853 {

inline constexpr int kStages = 12;          // stages of one step (the 13th is FSAL, f(t+h, y+h))
inline constexpr int kExtendedStages = 16;  // + 3 more for the 7th-order dense output

// Nodes c_i.
inline constexpr std::array<double, kExtendedStages> kC = {0.0,
                                                           0.526001519587677318785587544488e-01,
                                                           0.789002279381515978178381316732e-01,
                                                           0.118350341907227396726757197510,
                                                           0.281649658092772603273242802490,
                                                           0.333333333333333333333333333333,
                                                           0.25,
                                                           0.307692307692307692307692307692,
                                                           0.651282051282051282051282051282,
                                                           0.6,
                                                           0.857142857142857142857142857142,
                                                           1.0,
                                                           1.0,
                                                           0.1,
                                                           0.2,
                                                           0.777777777777777777777777777778};

// Runge-Kutta matrix a_ij (row i uses stages 0..i-1). Row 12 is the 8th-order weight vector b
// (its stage is f at the new point), rows 13..15 feed the dense output.
inline constexpr std::array<std::array<double, kExtendedStages>, kExtendedStages> kA = {{
    {},
    {5.26001519587677318785587544488e-2},
    {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
    {2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2},
    {2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1,
     9.24834003261792003115737966543e-1},
    {3.7037037037037037037037037037e-2, 0.0, 0.0, 1.70828608729473871279604482173e-1,
     1.25467687566822425016691814123e-1},
    {3.7109375e-2, 0.0, 0.0, 1.70252211019544039314978060272e-1, 6.02165389804559606850219397283e-2,
     -1.7578125e-2},
    {3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
     1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
     8.27378916381402288758473766002e-3},
    {6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825,
     -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
     2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1},
    {4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468,
     -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
     1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
     -2.03312017085086261358222928593e-2},
    {-9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209,
     1.09143734899672957818500254654, -8.14978701074692612513997267357,
     -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
     2.49360555267965238987089396762, -3.0467644718982195003823669022},
    {2.27331014751653820792359768449, 0.0, 0.0, -1.05344954667372501984066689879e1,
     -2.00087205822486249909675718444, -1.79589318631187989172765950534e1,
     2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
     -8.87285693353062954433549289258, 1.23605671757943030647266201528e1,
     6.43392746015763530355970484046e-1},
    {5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0, 0.0, 4.45031289275240888144113950566,
     1.89151789931450038304281599044, -5.8012039600105847814672114227,
     3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1,
     2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2},
    {5.61675022830479523392909219681e-2, 0.0, 0.0, 0.0, 0.0, 0.0,
     2.53500210216624811088794765333e-1, -2.46239037470802489917441475441e-1,
     -1.24191423263816360469010140626e-1, 1.5329179827876569731206322685e-1,
     8.20105229563468988491666602057e-3, 7.56789766054569976138603589584e-3, -8.298e-3},
    {3.18346481635021405060768473261e-2, 0.0, 0.0, 0.0, 0.0, 2.83009096723667755288322961402e-2,
     5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2, 0.0, 0.0,
     -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
     -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1},
    {-4.28896301583791923408573538692e-1, 0.0, 0.0, 0.0, 0.0, -4.69762141536116384314449447206,
     7.68342119606259904184240953878, 4.06898981839711007970213554331,
     3.56727187455281109270669543021e-1, 0.0, 0.0, 0.0, -1.39902416515901462129418009734e-3,
     2.9475147891527723389556272149, -9.15095847217987001081870187138},
}};

// 5th-order error estimator: err5 = h * sum_i kE5[i] k_i (Hairer's er1..er12).
inline constexpr std::array<double, kStages> kE5 = {0.1312004499419488073250102996e-1,
                                                    0.0,
                                                    0.0,
                                                    0.0,
                                                    0.0,
                                                    -0.1225156446376204440720569753e1,
                                                    -0.4957589496572501915214079952,
                                                    0.1664377182454986536961530415e1,
                                                    -0.3503288487499736816886487290,
                                                    0.3341791187130174790297318841,
                                                    0.8192320648511571246570742613e-1,
                                                    -0.2235530786388629525884427845e-1};

// 3rd-order estimator: err3 = h * (sum_i b_i k_i - bhh1 k_0 - bhh2 k_8 - bhh3 k_11).
inline constexpr double kBhh1 = 0.244094488188976377952755905512;
inline constexpr double kBhh2 = 0.733846688281611857341361741547;
inline constexpr double kBhh3 = 0.220588235294117647058823529412e-1;

// Dense output: rows d4..d7 of Hairer's contd8 coefficients, over the 16 extended stages.
inline constexpr std::array<std::array<double, kExtendedStages>, 4> kD = {{
    {-0.84289382761090128651353491142e1, 0.0, 0.0, 0.0, 0.0, 0.56671495351937776962531783590,
     -0.30689499459498916912797304727e1, 0.23846676565120698287728149680e1,
     0.21170345824450282767155149946e1, -0.87139158377797299206789907490,
     0.22404374302607882758541771650e1, 0.63157877876946881815570249290,
     -0.88990336451333310820698117400e-1, 0.18148505520854727256656404962e2,
     -0.91946323924783554000451984436e1, -0.44360363875948939664310572000e1},
    {0.10427508642579134603413151009e2, 0.0, 0.0, 0.0, 0.0, 0.24228349177525818288430175319e3,
     0.16520045171727028198505394887e3, -0.37454675472269020279518312152e3,
     -0.22113666853125306036270938578e2, 0.77334326684722638389603898808e1,
     -0.30674084731089398182061213626e2, -0.93321305264302278729567221706e1,
     0.15697238121770843886131091075e2, -0.31139403219565177677282850411e2,
     -0.93529243588444783865713862664e1, 0.35816841486394083752465898540e2},
    {0.19985053242002433820987653617e2, 0.0, 0.0, 0.0, 0.0, -0.38703730874935176555105901742e3,
     -0.18917813819516756882830838328e3, 0.52780815920542364900561016686e3,
     -0.11573902539959630126141871134e2, 0.68812326946963000169666922661e1,
     -0.10006050966910838403183860980e1, 0.77771377980534432092869265740,
     -0.27782057523535084065932004339e1, -0.60196695231264120758267380846e2,
     0.84320405506677161018159903784e2, 0.11992291136182789328035130030e2},
    {-0.25693933462703749003312586129e2, 0.0, 0.0, 0.0, 0.0, -0.15418974869023643374053993627e3,
     -0.23152937917604549567536039109e3, 0.35763911791061412378285349910e3,
     0.93405324183624310003907691704e2, -0.37458323136451633156875139351e2,
     0.10409964950896230045147246184e3, 0.29840293426660503123344363579e2,
     -0.43533456590011143754432175058e2, 0.96324553959188282948394950600e2,
     -0.39177261675615439165231486172e2, -0.14972683625798562581422125276e3},
}};

// Step-size control of DOP853 (Hairer et al., eq. II.4.13 with the code's defaults): the new
// step is h / clamp(err^(1/8) / safety, 1/6, 3).
inline constexpr double kSafety = 0.9;
inline constexpr double kMinShrink = 1.0 / 3.0;  // never shrink below h/3 per attempt...
inline constexpr double kMaxGrow = 6.0;          // ...nor grow beyond 6h

}  // namespace dop853

struct StepControl {
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-6;
  double max_step = 3600.0;  // magnitude
  double min_step = 1e-6;    // magnitude; an error that needs less is a failure
  long max_steps = 5'000'000;
  int controlled_components = 0;  // error control on y[0..n); 0 = all components
};

enum class StepFailure { None, TooManySteps, StepTooSmall, NotFinite };

// The 7th-order continuous extension of one accepted step:
// y(t_old + theta h) = y_old + theta (F0 + (1-theta) (F1 + theta (F2 + (1-theta) (F3 + ...)))).
template <int N>
struct Dop853DenseStep {
  using Vec = Eigen::Matrix<double, N, 1>;
  double t_old = 0.0;
  double h = 0.0;
  Vec y_old;
  std::array<Vec, 7> f;

  Vec evaluate(double t) const {
    const double theta = (t - t_old) / h;
    const double theta1 = 1.0 - theta;
    Vec acc = f[6] * theta;
    acc = (acc + f[5]) * theta1;
    acc = (acc + f[4]) * theta;
    acc = (acc + f[3]) * theta1;
    acc = (acc + f[2]) * theta;
    acc = (acc + f[1]) * theta1;
    acc = (acc + f[0]) * theta;
    return y_old + acc;
  }
};

// One DOP853 integration, step by step. `Rhs` is callable as rhs(t, y, dydt) with
// `const Vec& y` and `Vec& dydt`. The caller drives it with step_toward(t_end) and may ask for
// the dense output of the last accepted step (three more right-hand-side evaluations, done
// lazily and only once per step).
template <int N, typename Rhs>
class Dop853Stepper {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  Dop853Stepper(Rhs& rhs, double t0, const Vec& y0, double initial_step, StepControl control)
      : rhs_(rhs), control_(control), t_(t0), y_(y0), h_(std::abs(initial_step)) {
    if (control_.controlled_components <= 0 || control_.controlled_components > y0.size()) {
      control_.controlled_components = static_cast<int>(y0.size());
    }
    rhs_(t_, y_, f_current_);
    ++evaluations_;
  }

  double t() const { return t_; }
  const Vec& y() const { return y_; }
  long accepted_steps() const { return accepted_; }
  long rejected_steps() const { return rejected_; }
  long evaluations() const { return evaluations_; }
  // The step size the controller proposes next (magnitude).
  double step_size() const { return h_; }
  // dy/dt at (t(), y()), evaluated once per step anyway (first same as last).
  const Vec& derivative() const { return f_current_; }

  // Takes one accepted step toward t_end (never past it) and returns StepFailure::None, or the
  // reason it cannot go on. Does nothing when t() == t_end.
  StepFailure step_toward(double t_end) {
    using namespace dop853;
    if (t_ == t_end) return StepFailure::None;
    const double direction = t_end > t_ ? 1.0 : -1.0;
    bool rejected_before = false;
    // Stage 0 is f at the current point; k_ keeps the stages of the last accepted step until
    // here, so that its dense output stays available until the next step starts.
    k_[0] = f_current_;
    dense_ready_ = false;
    while (true) {
      if (accepted_ + rejected_ >= control_.max_steps) return StepFailure::TooManySteps;
      const double h_requested = std::min(h_, control_.max_step);
      double h_mag = h_requested;
      const double remaining = std::abs(t_end - t_);
      bool last = false;
      if (h_mag >= remaining) {
        h_mag = remaining;
        last = true;
      }
      const double h = direction * h_mag;

      // Stages 1..11 and the FSAL stage 12 at the new point.
      for (int i = 1; i < kStages; ++i) {
        stage_y_ = y_;
        for (int j = 0; j < i; ++j) {
          if (kA[i][j] != 0.0) stage_y_ += (h * kA[i][j]) * k_[j];
        }
        rhs_(t_ + kC[i] * h, stage_y_, k_[i]);
      }
      y_new_ = y_;
      for (int j = 0; j < kStages; ++j) {
        if (kA[kStages][j] != 0.0) y_new_ += (h * kA[kStages][j]) * k_[j];
      }
      evaluations_ += kStages - 1;

      // Error estimate (Hairer et al., DOP853 code): the 5th-order estimate, softened by the
      // 3rd-order one so that a lucky small err5 does not allow an overly long step.
      double err5_sq = 0.0;
      double err3_sq = 0.0;
      const int n = control_.controlled_components;
      for (int c = 0; c < n; ++c) {
        const double scale =
            control_.absolute_tolerance +
            control_.relative_tolerance * std::max(std::abs(y_[c]), std::abs(y_new_[c]));
        double e5 = 0.0;
        double bsum = 0.0;
        for (int j = 0; j < kStages; ++j) {
          e5 += kE5[j] * k_[j][c];
          bsum += kA[kStages][j] * k_[j][c];
        }
        const double e3 = bsum - kBhh1 * k_[0][c] - kBhh2 * k_[8][c] - kBhh3 * k_[11][c];
        err5_sq += (e5 / scale) * (e5 / scale);
        err3_sq += (e3 / scale) * (e3 / scale);
      }
      double denominator = err5_sq + 0.01 * err3_sq;
      if (denominator <= 0.0) denominator = 1.0;
      const double err = h_mag * err5_sq / std::sqrt(static_cast<double>(n) * denominator);
      if (!std::isfinite(err)) {
        // A stage left the domain of the dynamics (e.g. through the Earth's centre): shrink.
        ++rejected_;
        h_ = h_mag * kMinShrink;
        if (h_ < control_.min_step) return StepFailure::NotFinite;
        rejected_before = true;
        continue;
      }

      const double fac = std::pow(err, 1.0 / 8.0) / kSafety;
      if (err <= 1.0) {
        const double t_new = last ? t_end : t_ + h;
        rhs_(t_new, y_new_, k_[kStages]);
        ++evaluations_;
        // Keep what the dense output needs before moving on.
        t_old_ = t_;
        y_old_ = y_;
        h_old_ = h;
        t_ = t_new;
        y_ = y_new_;
        f_current_ = k_[kStages];
        ++accepted_;
        double grow = 1.0 / std::clamp(fac, 1.0 / kMaxGrow, 1.0 / kMinShrink);
        if (rejected_before) grow = std::min(grow, 1.0);
        h_ = h_mag * grow;
        // A step cut short to land on t_end says nothing against the step proposed before it.
        if (last) h_ = std::max(h_, h_requested);
        return StepFailure::None;
      }
      ++rejected_;
      rejected_before = true;
      h_ = h_mag / std::min(1.0 / kMinShrink, fac);
      if (h_ < control_.min_step) return StepFailure::StepTooSmall;
    }
  }

  // The continuous extension of the last accepted step (valid on [t_old, t]).
  const Dop853DenseStep<N>& dense_output() {
    using namespace dop853;
    if (dense_ready_) return dense_;
    auto& k = k_;
    const double h = h_old_;
    for (int s = kStages + 1; s < kExtendedStages; ++s) {
      stage_y_ = y_old_;
      for (int j = 0; j < s; ++j) {
        if (kA[s][j] != 0.0) stage_y_ += (h * kA[s][j]) * k[j];
      }
      rhs_(t_old_ + kC[s] * h, stage_y_, k[s]);
      ++evaluations_;
    }
    dense_.t_old = t_old_;
    dense_.h = h;
    dense_.y_old = y_old_;
    const Vec delta_y = y_ - y_old_;
    dense_.f[0] = delta_y;
    dense_.f[1] = h * k[0] - delta_y;
    dense_.f[2] = delta_y - h * k[kStages] - dense_.f[1];
    for (int r = 0; r < 4; ++r) {
      Vec acc = Vec::Zero(y_.size());
      for (int j = 0; j < kExtendedStages; ++j) {
        if (kD[r][j] != 0.0) acc += kD[r][j] * k[j];
      }
      dense_.f[3 + r] = h * acc;
    }
    dense_ready_ = true;
    return dense_;
  }

 private:
  Rhs& rhs_;
  StepControl control_;
  double t_;
  Vec y_;
  double h_;
  std::array<Vec, dop853::kExtendedStages> k_;
  Vec stage_y_;
  Vec y_new_;
  long accepted_ = 0;
  long rejected_ = 0;
  long evaluations_ = 0;

  // Last accepted step, for the dense output.
  double t_old_ = 0.0;
  double h_old_ = 0.0;
  Vec y_old_;
  Vec f_current_;
  bool dense_ready_ = false;
  Dop853DenseStep<N> dense_;
};

}  // namespace argus::astro::detail
