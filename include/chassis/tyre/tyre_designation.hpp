#pragma once
/// @file
/// The size and service description moulded on a tyre's sidewall ("215/65 R15 95H", book Sect. 1.4.2), parsed
/// into numbers, with the geometry that follows from them: sidewall height, unladen diameter, circumference and
/// revolutions per km. The loaded and effective rolling radius estimates are in tyre_radius.hpp.
///
/// The designation's own numbers keep their native units (section width in mm, aspect ratio in %, rim
/// diameter in inches, speed in km/h) because that is how they are written and looked up; derived lengths are
/// given in mm with the suffix `_mm`, and the radius functions return metres.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace chassis::tyre {

/// Carcass construction, from the letter between aspect ratio and rim diameter.
enum class Construction {
  kRadial,      ///< "R" (also "ZR", "RF")
  kBiasBelted,  ///< "B"
  kDiagonal,    ///< "D" or "-" (cross-ply)
};

/// Tyre class marked before the size.
enum class TyrePrefix {
  kNone,            ///< metric (ETRTO / ISO) size
  kPassenger,       ///< "P": P-metric passenger car tyre (US Tire and Rim Association)
  kLightTruck,      ///< "LT": light truck tyre
  kTemporarySpare,  ///< "T": temporary-use spare
  kSpecialTrailer,  ///< "ST": special trailer tyre
};

/// Largest load index in the ISO 4000-1 / ISO 4209-1 / ETRTO table.
inline constexpr int kMaxLoadIndex = 279;

/// A parsed tyre designation. Forms: metric "215/65 R15 95H"; flotation "31x10.50R15 109Q" (overall diameter
/// x section width, both in inches); with prefix P, LT, T or ST; suffix C (commercial) or LT after the rim;
/// dual load indices "104/102R" (single/dual fitment); the ZR marking; bracketed "(96Y)"; suffixes
/// XL/RF/REINF(ORCED) and run-flat markings.
struct TyreDesignation {
  std::string text;  ///< the code as given
  TyrePrefix prefix = TyrePrefix::kNone;
  std::string prefix_code;        ///< "", "P", "LT", "T" or "ST"
  bool flotation = false;         ///< inch flotation size (31x10.50R15)
  double width_mm = 0.0;          ///< nominal section width in mm (flotation: section_width_in * 25.4)
  double aspect_ratio_pct = 0.0;  ///< nominal sidewall height / section width in % (flotation: derived)
  std::optional<double> overall_diameter_in;  ///< flotation only: overall diameter as marked, in inches
  std::optional<double> section_width_in;     ///< flotation only: section width as marked, in inches
  Construction construction = Construction::kRadial;
  std::string construction_code;  ///< "R", "B" or "D" ("-" is stored as "D")
  bool zr = false;                ///< "ZR": speed capability above 240 km/h
  bool run_flat = false;  ///< "RF" construction ("205/55 RF16") or a run-flat suffix (RFT, ROF, SSR, ...)
  double rim_diameter_in = 0.0;     ///< nominal rim (bead seat) diameter in inches, e.g. 15 or 22.5
  bool commercial = false;          ///< "C" after the rim: tyre for commercial vehicles (vans)
  bool light_truck_suffix = false;  ///< "LT" after the rim (31x10.50R15LT)
  bool extra_load = false;          ///< XL, RF, REINF or REINFORCED: reinforced / extra-load tyre
  std::vector<int> load_indices;    ///< none (size only), one, or two (single / dual fitment), each 0..279
  std::vector<double> load_capacity_kg;     ///< load per tyre for each index, kg (ISO 4000-1 / ETRTO table)
  std::optional<std::string> speed_symbol;  ///< "H", "A8", ... without brackets; absent for a size only
  bool service_in_brackets = false;         ///< "(96Y)": the capability is above the symbol's speed (ETRTO)
  /// Reference speed in km/h: the speed symbol's speed, or 240 for ZR without a service description.
  std::optional<double> max_speed_kmh;
  bool speed_open_ended = false;  ///< true: the capability is *above* max_speed_kmh (ZR alone, "(W)", "(Y)")
  std::vector<std::string> suffixes;  ///< suffix words as accepted, upper case, e.g. {"XL"}

  double sidewall_height_mm = 0.0;   ///< H = W * AR / 100, mm (flotation: (D - d_rim) / 2)
  double unladen_diameter_mm = 0.0;  ///< D = 25.4 d_rim + 2 H, mm (book Sect. 1.4.2)
  double circumference_mm = 0.0;     ///< C = pi D, mm (unladen, not the rolling circumference)
  double revs_per_km = 0.0;          ///< 1e6 / C: revolutions per km of the unladen circumference
};

/// Parses a tyre designation. Whitespace between the parts is optional ("215/65R15 95H" is the same as
/// "215/65 R 15 95 H"), case is ignored, and the service description (load index and speed symbol) may be
/// absent.
///
/// Speed rules (ETRTO, see MarkedSpeedCategory): a speed symbol gives its reference speed; "ZR" without a
/// service description means above 240 km/h (max_speed_kmh = 240, speed_open_ended); ZR is only valid with
/// V, W or Y; a bracketed service description "(96Y)" / "(92W)" means above 300 / 270 km/h and is only valid
/// with W or Y and with ZR in the size ("96(Y)" is read the same way).
///
/// Plausibility ranges, to catch typing errors: width 50..1000 mm, aspect ratio 10..120 %, rim 4..63 in; a
/// dual load index 1..10 below the single one.
/// @throws chassis::InputError when the code is malformed; the message quotes the code, names the character
///         (1-based) at which it stopped making sense and what was expected there, and shows a caret under it
TyreDesignation ParseTyreDesignation(std::string_view code);

/// The designation in canonical spelling, e.g. "215/65 R15 95H", "LT265/75 R16 123/120S",
/// "255/35 ZR19 (96Y)", "31x10.50R15 109Q". Parsing the result gives the same designation.
std::string FormatTyreDesignation(const TyreDesignation& t);

/// Load per tyre in kg for a load index, from the ISO 4000-1 / ETRTO table (e.g. 91 -> 615, 95 -> 690).
/// @throws chassis::InputError when the index is outside 0..279
double LoadIndexToKg(int load_index);

/// The smallest load index whose load is at least `load_kg`.
/// @param load_kg  load per tyre in kg, > 0, at most 136000 (index 279)
/// @throws chassis::InputError when the load is not positive or above the table
int MinimumLoadIndex(double load_kg);

}  // namespace chassis::tyre
