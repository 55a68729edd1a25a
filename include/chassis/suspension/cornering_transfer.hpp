#pragma once
/// @file
/// The suspension's lateral load transfer (book Sect. 3.8) handed to the chapter-1 cornering analysis
/// (mechanics::SolveCorneringLoads, SteadyCorneringLimits) in place of its rigid-body split. With the three
/// parts of each axle dF_f, dF_r from AnalyseLateralLoadTransfer at A_y > 0:
///   front share    s_f = dF_f T_f / (dF_f T_f + dF_r T_r)
///   moment factor  k_M = (dF_f T_f + dF_r T_r) / (m A_y h)   (= 1 + m_s g d phi / (m A_y h), book Eq. 3.18)
/// Both are independent of A_y in the linear roll model, so one evaluation serves every lateral acceleration;
/// the chapter-1 analysis then reproduces the suspension's transfers dF = s k_M F_y h / T exactly on the level.

#include "chassis/mechanics/cornering.hpp"
#include "chassis/mechanics/vehicle.hpp"
#include "chassis/suspension/load_transfer.hpp"

namespace chassis::suspension {

/// The lateral-transfer model of a vehicle's suspension from its load transfer `lt` (any A_y > 0).
/// @param v   the whole vehicle (mass m, CG height h, tracks T_f, T_r)
/// @param lt  the result of AnalyseLateralLoadTransfer (or SuspensionResult::load_transfer) for v
/// @throws chassis::InputError when lt was evaluated at A_y <= 0 (no transfer to share)
mechanics::LateralLoadTransferModel CorneringTransferModel(const mechanics::Vehicle& v,
                                                           const LateralLoadTransfer& lt);

}  // namespace chassis::suspension
