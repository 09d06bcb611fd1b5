// The "+" rotor layout of actuator = 1. Body axes x forward, y left, z up;
// rotor 1 front (+x), 2 left (+y), 3 back (-x), 4 right (-y), each at arm
// length l from the centre; 1 and 3 spin clockwise seen from above, 2 and 4
// counter-clockwise, so a thrust F_i gives a yaw reaction torque of
// +c_yaw F_i (1, 3) or -c_yaw F_i (2, 4). In the paper's generalized inputs
// (torque = l u for roll and pitch, yawArm u for yaw, yawArm = l or 1):
//   u_z = F1 + F2 + F3 + F4      u_phi = F2 - F4      u_theta = F3 - F1
//   u_psi = kappa (F1 - F2 + F3 - F4),   kappa = c_yaw / yawArm
#ifndef ROTORS_H
#define ROTORS_H

#define N_ROTORS 4

// Commanded thrusts F = M^-1 u of the mixer above (unsaturated).
void rotorMix(double kappa, const double u[N_ROTORS], double F[N_ROTORS]);

// Generalized inputs u = M F of delivered thrusts F.
void rotorUnmix(double kappa, const double F[N_ROTORS], double u[N_ROTORS]);

#endif
