/*
 * Fig. 5 from C: the planar arm of Sec. 6.1 reaches for (-2.5, 0) with W = diag(9, 4, 1)
 * (Eq. 48); half a second in, joint 1 fails and its brake locks it. The controller
 * notices, balances the swing angle, releases the brake, lets gravity carry the joint to
 * a lock value inside K_1, brakes again and finishes the task. A simulated arm (Eq. 9)
 * stands in for the real one; the loop runs until a second after the hand arrives, as
 * the Rust scenario `planar-fig5` does, and prints the final hand error.
 *
 * Build (from the workspace root):
 *   cargo build -p swingarm-capi --release
 *   cc -std=c99 -Icapi/include examples/c/fig5.c target/release/libswingarm_capi.a \
 *      -lpthread -ldl -lm -o fig5
 */
#include <math.h>
#include <stdio.h>

#include "swingarm.h"

#define FAIL(what, status, message)                                                       \
    do {                                                                                  \
        fprintf(stderr, "%s: %s: %s\n", what, swingarm_status_message(status), message); \
        return 1;                                                                         \
    } while (0)

int main(void)
{
    const int32_t arm = SWINGARM_ARM_PLANAR3R;
    const double start[3] = {-1.2, 0.4, 0.3};
    const double target[3] = {-2.5, 0.0, 0.0};
    const double failure_time = 0.5;
    const double hold = 1.0;
    const double time_limit = 90.0;
    char message[256] = "";
    swingarm_settings settings;
    swingarm_controller *controller = NULL;
    swingarm_plant *plant = NULL;
    swingarm_measurement measured;
    swingarm_command command;
    double hand[3];
    double arrived = -1.0;
    int failed = 0;
    long tick;
    int32_t status;

    swingarm_settings_default(&settings);
    settings.weights[0] = 9.0;
    settings.weights[1] = 4.0;
    settings.weights[2] = 1.0;
    /* No lock ranges given: the range finder finds each joint's K_i now, before the loop. */
    status = swingarm_controller_new(arm, &settings, NULL, start, target, 20.0, &controller,
                                     message, sizeof message);
    if (status != SWINGARM_OK) {
        FAIL("the controller", status, message);
    }
    status = swingarm_plant_new(arm, 0.0, 0.0, start, 1, &plant, message, sizeof message);
    if (status != SWINGARM_OK) {
        swingarm_controller_free(controller);
        FAIL("the plant", status, message);
    }
    for (tick = 0;; ++tick) {
        const double t = (double)tick * settings.period;
        int32_t phase;
        if (!failed && t >= failure_time) {
            swingarm_plant_fail(plant, 1, SWINGARM_MODE_LOCKED); /* the actuator dies */
            failed = 1;
        }
        /* One control tick: measure, step, actuate. */
        swingarm_plant_measure(plant, &measured);
        swingarm_controller_step(controller, &measured, &command);
        if (command.event.kind != SWINGARM_EVENT_NONE) {
            printf("%8.3f s  event %d, joint %d, value %.6f\n", t, (int)command.event.kind,
                   (int)command.event.joint, command.event.value);
        }
        swingarm_controller_phase(controller, &phase, NULL);
        if (phase == SWINGARM_PHASE_FAULTED) {
            swingarm_controller_fault(controller, message, sizeof message);
            break;
        }
        if (phase == SWINGARM_PHASE_HOLDING && arrived < 0.0) {
            arrived = t;
        }
        if (arrived >= 0.0 && t >= arrived + hold) {
            break;
        }
        if (t > time_limit) {
            snprintf(message, sizeof message, "no arrival within %.0f s", time_limit);
            break;
        }
        status = swingarm_plant_advance(plant, &command, settings.period, message,
                                        sizeof message);
        if (status != SWINGARM_OK) {
            break;
        }
    }
    swingarm_plant_measure(plant, &measured);
    swingarm_hand_position(arm, measured.q, hand);
    swingarm_plant_free(plant);
    swingarm_controller_free(controller);
    if (message[0] != '\0') {
        fprintf(stderr, "the run stopped: %s\n", message);
        return 1;
    }
    printf("hand at (%.6f, %.6f)\n", hand[0], hand[1]);
    printf("final hand error: %.17g m\n",
           sqrt((hand[0] - target[0]) * (hand[0] - target[0])
                + (hand[1] - target[1]) * (hand[1] - target[1])
                + (hand[2] - target[2]) * (hand[2] - target[2])));
    return 0;
}
