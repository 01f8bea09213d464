/*
 * swingarm's C interface: the failure-tolerant controller of a bundled arm (English &
 * Maciejewski, "Failure Tolerance through Active Braking"), a simulated arm to run it
 * against, the hand's position and the failure-mode rates of Eqs. 21-32.
 *
 * Link libswingarm_capi.a (with -lpthread -ldl -lm) or libswingarm_capi.so. Every
 * function returns a status code (SWINGARM_OK or an error below; swingarm_status_message
 * says what it means) and, where it takes a message buffer, writes the error's message
 * into it, NUL-terminated and cut to fit. No panic crosses the boundary. Only
 * swingarm_controller_new and swingarm_plant_new allocate; stepping never does.
 *
 * Arrays of SWINGARM_MAX_JOINTS entries hold one entry per joint, from joint 1; an arm
 * of n joints reads and writes the first n. Joints are numbered from 1.
 *
 * This header is written by hand; a test holds it to the Rust declarations.
 */
#ifndef SWINGARM_CAPI_H
#define SWINGARM_CAPI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The most joints of a bundled arm: the length of every per-joint array. */
#define SWINGARM_MAX_JOINTS 7

/* Status codes. */
#define SWINGARM_OK 0
#define SWINGARM_NULL_POINTER 1
#define SWINGARM_INVALID_ARGUMENT 2
#define SWINGARM_CONTROL_ERROR 3
#define SWINGARM_FAILURE_ERROR 4
#define SWINGARM_DYNAMICS_ERROR 5
#define SWINGARM_PANIC 6

/* The bundled arms. */
#define SWINGARM_ARM_PLANAR3R 0
#define SWINGARM_ARM_K1207I 1
#define SWINGARM_ARM_PANDA 2
#define SWINGARM_ARM_UR5 3
#define SWINGARM_ARM_XARM7 4

/* Brake switches of a command. */
#define SWINGARM_BRAKE_NONE 0
#define SWINGARM_BRAKE_APPLY 1
#define SWINGARM_BRAKE_RELEASE 2

/* Events of a command (the value each carries). */
#define SWINGARM_EVENT_NONE 0
#define SWINGARM_EVENT_FAILURE_DETECTED 1 /* the torque residual (N m) */
#define SWINGARM_EVENT_LOCK_CHOSEN 2      /* the lock value in K_i (rad) */
#define SWINGARM_EVENT_RELEASED 3         /* the swing angle at release (rad) */
#define SWINGARM_EVENT_LOCKED 4           /* where the joint is held (rad) */
#define SWINGARM_EVENT_ARRIVED 5          /* the hand's distance from the target (m) */
#define SWINGARM_EVENT_FAULT 6            /* see swingarm_controller_fault */

/* Phases of the controller's plan (Sec. 4, Fig. 5). */
#define SWINGARM_PHASE_TRACKING 0
#define SWINGARM_PHASE_BALANCING 1
#define SWINGARM_PHASE_SWINGING 2
#define SWINGARM_PHASE_APPROACHING 3
#define SWINGARM_PHASE_HOLDING 4
#define SWINGARM_PHASE_FAULTED 5

/* How a failed joint moves. */
#define SWINGARM_MODE_LOCKED 0
#define SWINGARM_MODE_FREE_SWINGING 1

/* The controller's settings; swingarm_settings_default fills them. */
typedef struct swingarm_settings {
    double period;
    double weights[SWINGARM_MAX_JOINTS];
    double stiffness;
    double damping;
    double motor_inertia;
    double motor_friction;
    double detection;
    double release;
    double lock_tolerance;
    double joint_speed;
    double joint_acceleration;
    double hand_speed;
    uint32_t candidates;
    double max_rate;
    double max_acceleration;
    double resolution;
    double brake_time;
} swingarm_settings;

/* What the controller reads each tick: joint values (rad) and rates (rad/s). */
typedef struct swingarm_measurement {
    double q[SWINGARM_MAX_JOINTS];
    double qd[SWINGARM_MAX_JOINTS];
} swingarm_measurement;

/* What happened in a tick: SWINGARM_EVENT_..., the joint (from 1, 0 for none), a value. */
typedef struct swingarm_event {
    int32_t kind;
    int32_t joint;
    double value;
} swingarm_event;

/* What the controller commands each tick: torques (N m, always finite), brake switches
   (SWINGARM_BRAKE_..., applied before the torques) and the event. */
typedef struct swingarm_command {
    double torque[SWINGARM_MAX_JOINTS];
    int32_t brakes[SWINGARM_MAX_JOINTS];
    swingarm_event event;
} swingarm_command;

/* A controller of a bundled arm, and a simulated arm. */
typedef struct swingarm_controller swingarm_controller;
typedef struct swingarm_plant swingarm_plant;

/* The message of a status code: a static string. */
const char *swingarm_status_message(int32_t status);

/* The number of joints of arm. */
int32_t swingarm_arm_dof(int32_t arm, uint32_t *dof);

/* The default settings: 1 kHz, W = I, no motor. */
int32_t swingarm_settings_default(swingarm_settings *settings);

/* A controller of arm moving its hand from where start (n numbers) puts it to target (3
   numbers) in duration s. lock_ranges is 2 n numbers (K_i of each joint as lower, upper;
   NaN, NaN for none) or NULL to find them now by the range finder (Sec. 5.1). Allocates;
   free *out with swingarm_controller_free. */
int32_t swingarm_controller_new(int32_t arm, const swingarm_settings *settings,
                                const double *lock_ranges, const double *start,
                                const double *target, double duration,
                                swingarm_controller **out, char *message, size_t len);

/* Frees a controller (NULL is ignored). */
void swingarm_controller_free(swingarm_controller *controller);

/* One control tick. A measurement the controller cannot trust is its fault path: the
   command applies every brake and reports SWINGARM_EVENT_FAULT. Never allocates. */
int32_t swingarm_controller_step(swingarm_controller *controller,
                                 const swingarm_measurement *measured,
                                 swingarm_command *command);

/* The phase (SWINGARM_PHASE_...) and the controller's time (s); either may be NULL. */
int32_t swingarm_controller_phase(const swingarm_controller *controller, int32_t *phase,
                                  double *time);

/* The latched fault's message (empty if none); SWINGARM_CONTROL_ERROR when there is one. */
int32_t swingarm_controller_fault(const swingarm_controller *controller, char *message,
                                  size_t len);

/* A simulated arm at rest at start (n numbers), each joint's motor adding its inertia and
   friction, a period integrated in substeps RK4 steps. Allocates; free *out with
   swingarm_plant_free. */
int32_t swingarm_plant_new(int32_t arm, double motor_inertia, double motor_friction,
                           const double *start, uint32_t substeps, swingarm_plant **out,
                           char *message, size_t len);

/* Frees a plant (NULL is ignored). */
void swingarm_plant_free(swingarm_plant *plant);

/* Joint joint (from 1) fails: SWINGARM_MODE_LOCKED (its brake engages where it is) or
   SWINGARM_MODE_FREE_SWINGING. */
int32_t swingarm_plant_fail(swingarm_plant *plant, int32_t joint, int32_t mode);

/* What the plant's sensors read. */
int32_t swingarm_plant_measure(const swingarm_plant *plant, swingarm_measurement *measured);

/* The plant under command for period s (Eq. 9). */
int32_t swingarm_plant_advance(swingarm_plant *plant, const swingarm_command *command,
                               double period, char *message, size_t len);

/* The hand's position (3 numbers) at q (n numbers). */
int32_t swingarm_hand_position(int32_t arm, const double *q, double *position);

/* Eqs. 21 and 25: joint rates (n into rates_out) moving the hand at velocity (3 numbers,
   m/s) with joint failed in mode (locked at its value in q, or free-swinging), least in
   the metric of the weight whose diagonal is weights (n numbers). */
int32_t swingarm_failure_rates(int32_t arm, int32_t joint, int32_t mode, const double *q,
                               const double *weights, const double *velocity,
                               double *rates_out, char *message, size_t len);

/* Eq. 29: healthy joint rates changing locked joint's swing angle at swing_rate (rad/s). */
int32_t swingarm_rates_for_swing_rate(int32_t arm, int32_t joint, const double *q,
                                      const double *weights, double swing_rate,
                                      double *rates_out, char *message, size_t len);

/* Eq. 32: healthy joint rates moving free-swinging joint at joint_rate (rad/s). */
int32_t swingarm_rates_for_joint_rate(int32_t arm, int32_t joint, const double *q,
                                      const double *weights, double joint_rate,
                                      double *rates_out, char *message, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SWINGARM_CAPI_H */
