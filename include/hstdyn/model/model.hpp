#pragma once
/// @file
/// The immutable model: its bodies (the presets' 15 rigid ones), their active coordinates and the
/// force elements between them. Built once from the parameters, then only read; all mutable state and scratch space
/// lives in hstdyn::Data (the model/data split of Pinocchio and MuJoCo).
///
/// Each body declares its coordinates (model/body.hpp), small displacements about its nominal
/// (unloaded, springs at free length) position; a rigid body's are x, y, z of its centre of mass in
/// the vehicle frame (m) and roll, pitch, yaw about the vehicle axes x, y, z (rad). A model kind
/// activates a subset of them; the vertical-plane model
/// is the same assembly with y, roll and yaw locked (and the wheelsets' pitch, which is their spin and
/// follows the speed); full3d keeps every coordinate but the axle boxes' rotations, a wheelset's pitch
/// being the perturbation of its spin. See docs/model.md for the derivation.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hstdyn/core/scenario.hpp"
#include "hstdyn/model/body.hpp"
#include "hstdyn/model/vehicle_params.hpp"

namespace hstdyn {

class ForceElement;
class BearingModel;
class BearingElement;
class WheelRailContact;
namespace track { class Profile; class Track; }
namespace contact { class ContactTable; }

class Model {
 public:
  Model();
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  ModelKind kind = ModelKind::vertical2d;
  VehicleParams params;
  double speed = 0;          ///< V, forward speed of the vehicle, m/s
  double wheel_radius = 0;   ///< R, m
  double gravity = 0;        ///< g, m/s²
  int nq = 0;                ///< number of active coordinates
  int nc = 0;                ///< number of all the bodies' coordinates, locked included (Data's flat state)
  int nx = 0;                ///< number of the elements' internal states
  /// The integrated state is y = [q; v; x]: coordinates, their rates, the elements' states.
  int state_size() const { return 2 * nq + nx; }

  std::vector<Body> bodies;  ///< in the layout's order (the preset: carbody, bogie1..2, wheelset1..4, axlebox1..8)
  Eigen::VectorXd mass_diag; ///< diagonal of the mass matrix over the active coordinates
  Eigen::VectorXd inv_mass_diag;  ///< its inverse
  /// Active coordinate i is coordinate active_coord[i] of body active_body[i]: the right-hand side
  /// walks these lists instead of testing every body's six coordinates.
  std::vector<int> active_body, active_coord;
  /// Its place in Data's flat state: the body's offset plus the coordinate.
  std::vector<int> active_offset;
  /// The modal bodies, whose own elastic, damping and weight forces the right-hand side adds.
  std::vector<int> modal_bodies;

  /// The spinning bodies: body gyroscopic[k].body turns about its own y axis at the prescribed rate
  /// gyroscopic[k].spin (rad/s; a wheelset rolling at V: V/R). With its roll and yaw both active,
  /// its angular momentum I_y Ω along the tilted axle (−ψ, 1, φ) gives the gyroscopic moments
  ///   M_x = I_y Ω ψ̇,   M_z = −I_y Ω φ̇      (N·m; they do no work: M·ω = 0),
  /// added to its generalized force (docs/model.md). Empty when no body has both.
  struct Spinning {
    int body;
    double spin;
  };
  std::vector<Spinning> gyroscopic;

  /// Every force element (suspensions, bearings, wheel-rail contacts); gravity is applied directly.
  std::vector<std::unique_ptr<const ForceElement>> elements;
  /// Total size of the elements' outputs (Data::outputs) and of their scratch space (Data::work).
  int num_outputs = 0;
  int work_size = 0;
  /// The bearings 1..8 and wheel-rail contacts 1..8 among the elements: the integrator asks the
  /// bearings' models for the times at which their force changes abruptly, the statics reports the
  /// loads of both, and a run counts the wheels' losses of contact.
  std::vector<const BearingElement*> bearings;
  std::vector<const WheelRailContact*> wheels;
  /// Bearing models of bearings 1..8, owned by their elements.
  std::vector<const BearingModel*> bearing_models;

  /// The track the bodies move about (shared, immutable): its rails under the wheels and its layout.
  std::shared_ptr<const track::Track> track;
  /// The wheel–rail contact tables of the scenario's profiles (shared, immutable): full3d's wheels
  /// look their contacts up in them; null in vertical2d.
  std::shared_ptr<const contact::ContactTable> contact_table;

  /// The car body's floor points for ride comfort (docs/comfort.md): mid-car and above each bogie
  /// centre, at the scenario's floor height, on the car's centre line. r is the point's position from
  /// the car body's centre of mass (m, vehicle axes).
  struct FloorPoint {
    std::string name;  ///< "centre", or the bogie's name
    int body;          ///< the car body
    Vec3 r;
  };
  std::vector<FloorPoint> floor_points;
  /// What an accelerometer fixed to the floor at p measures along the car body's axis c (kX, kY,
  /// kZ), less the static g on z (m/s²): the point's acceleration a + α × r in the body's track frame
  /// (small rotations; ω × (ω × r) is of second order) plus the frame's specific force f0
  /// (frame_specific_force: gravity and a curve's centripetal acceleration, in the frame's axes) turned
  /// into the body's axes by its small rotation θ relative to the frame, f0 − θ × f0. So the lateral
  /// channel holds g θ_roll, as a tilted accelerometer does, and in a curve the acceleration the cant
  /// leaves uncompensated. q and accel: the active coordinates and their accelerations, in order;
  /// the body's locked coordinates contribute nothing.
  double floor_acceleration(const FloorPoint& p, const double* q, const double* accel, const Vec3& f0, int c) const;
  /// The same along all three axes (x, y, z) at once, for a point whose several axes are read.
  Vec3 floor_accelerations(const FloorPoint& p, const double* q, const double* accel, const Vec3& f0) const;

  /// A train's cars, front first (one for a single vehicle): car c's bodies are bodies[first_body,
  /// end_body), its names carry `prefix` (empty for car 1, "car2_" for car 2: docs/channels.md), and
  /// its vehicle frame's origin lies at x = origin in the train's (car 1's) frame, m.
  struct Car {
    int first_body = 0, end_body = 0;
    std::string prefix{};
    double origin = 0;
  };
  std::vector<Car> cars;
  /// The couplers' stiffness along x, y, z (N/m) between car `front` and car front + 1 (0-based):
  /// the statics hold each group of cars that no stiff coupler joins along an axis apart.
  struct Coupling {
    int front = 0;
    Vec3 k = Vec3::Zero();
  };
  std::vector<Coupling> couplings;

  /// Body index of the car body, bogie b (1..2), wheelset w (1..4), axle box a (1..8) in the
  /// two-bogie layout of the presets (data/vehicles/): their bodies' order there. The first body is
  /// the vehicle's reference (its track frame is the vehicle frame).
  static constexpr int carbody() { return 0; }
  static constexpr int bogie(int b) { return b; }
  static constexpr int wheelset(int w) { return 2 + w; }
  static constexpr int axlebox(int a) { return 6 + a; }

  /// Name of active coordinate i, e.g. "bogie1_pitch".
  std::string coord_name(int i) const;
  /// Body and coordinate of active coordinate i.
  std::pair<int, int> coord_of(int i) const;
  double total_mass() const;
};

/// Numbers the coordinates of m.bodies as they stand: sets each body's offset and index, m.nc, m.nq,
/// the mass diagonal and its inverse, the active lists and the modal bodies. A body's active
/// coordinates are numbered together, bodies in order.
void number_coordinates(Model& m);

/// The attachment of a point (vehicle frame, m) to body `body` of a model whose coordinates are
/// numbered: its offset from the body's position, whether it turns with the body, and on a modal body
/// the modes' shape there.
Attachment attach(const Model& m, int body, const Vec3& point);

/// The layout's positions, evaluated (model/vehicle_layout.hpp): each body's nominal centre of mass
/// and each connection's point, vehicle frame, m. Throws std::invalid_argument for a reference that
/// names neither a vehicle parameter nor an earlier body.
struct LayoutPositions {
  std::vector<Vec3> bodies, connections;
};
LayoutPositions evaluate_layout(const VehicleParams& vehicle);

/// The x (m) of the foremost and of the hindmost connection whose law acts on the rails: the leading
/// and the trailing wheels.
std::pair<double, double> track_contact_span(const VehicleParams& vehicle);

/// The x (m, car 1's frame) of each car's vehicle-frame origin: 0 for car 1, each next car behind
/// the one before by half of each one's length over the coupler faces (vehicle.car_ends.length_m).
std::vector<double> car_origins(const Scenario& scenario);

/// As track_contact_span, over the whole train: the foremost wheel of car 1 and the hindmost of the
/// last car, in car 1's frame (for one car exactly track_contact_span(scenario.vehicle)).
std::pair<double, double> train_contact_span(const Scenario& scenario);

/// The vehicle's static wheel load: the weight of its layout's bodies over its wheels, N.
double static_wheel_load(const VehicleParams& vehicle);

/// The load at which the roughness's contact filter is taken (track/roughness.hpp): `vehicle`'s static
/// wheel load with `roughness.contact_filter: cnossos`, else 0 (unfiltered). The rails' roughness is
/// filtered at car 1's (rail_roughness_filter_load), a car's wheels at their own vehicle's.
double roughness_filter_load(const Scenario& scenario, const VehicleParams& vehicle);
double rail_roughness_filter_load(const Scenario& scenario);

/// The interval a run of the scenario covers, s: from the start of the run-in (≤ 0) to the end of the
/// recorded interval (sim/simulation.hpp explains the timeline).
std::pair<double, double> run_interval(const Scenario& scenario);

/// The coordinates (kX … kYaw) a body of `body` kind keeps in a `kind` model under `lock`; the others
/// are held at zero.
std::array<bool, 6> active_coords(ModelKind kind, BodyKind body, CoordinateLock lock);

/// Builds the model of a scenario on `track` (its irregularity already tapered; null: smooth and
/// straight) from the vehicle's layout: its bodies in order, then its connections in order, each made
/// by its law (forces/element_laws.hpp). Bearing models come from the registry
/// (bearing/registry.hpp); those that depend on the bearings' static loads get them from
/// `static_bearing_forces` (force of journal k on axle box k, N), or zero when it is null. Throws
/// InputError naming fault.bearing for a fault in a bearing the vehicle does not have. full3d needs
/// `contact_table`, the tables of the scenario's profile pair (std::invalid_argument without them).
std::shared_ptr<const Model> build_model(const Scenario& scenario, std::shared_ptr<const track::Track> track,
                                         const std::vector<Vec3>* static_bearing_forces = nullptr,
                                         std::shared_ptr<const contact::ContactTable> contact_table = nullptr);

}  // namespace hstdyn
