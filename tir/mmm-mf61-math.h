/* Elementary functions for the MF6.1 evaluation, inlined.
 *
 * A full combined-slip evaluation calls atan up to ~25 times and sin, cos and
 * tan another ~15. Through glibc's libm that alone took ~400 ns here, more than
 * the whole budget. These versions are accurate to two units in the last place
 * (atan relative, sin/cos absolute; tests/tir/test-mf61-math.c checks them
 * against libm), branch-free on the usual path, and two to three times
 * cheaper, since they need not round correctly in every case.
 *
 * atan: with c = |x| rounded to 5 significant bits (a table node, exact),
 * atan|x| = atan(c) + atan(t), t = (|x| - c) / (1 + |x| c), |t| <= 1/64; the odd
 * series of atan(t) to t^7 then leaves less than 1/4 ulp. Below 2^-10 the node
 * is 0; above 2^11, and for NaN and infinities, libm does the work.
 *
 * sin, cos, tan: x = n pi + r with |r| <= pi/2 (Cody-Waite, pi in two parts so
 * n pi is exact for |n| < 2^20), then the Taylor series of sin r to r^21 and
 * cos r to r^20, whose first omitted terms are below 2e-17. Beyond |x| = 1e6,
 * and for NaN and infinities, libm does the work. */
#pragma once

#include <math.h>
#include <stdint.h>
#include <string.h>

/* Inlined into every caller: a call would also spill every live floating-point
 * register (all are caller-saved on x86-64), and the evaluation holds many. */
#if defined(__GNUC__)
#define MMM_MF61_INLINE inline __attribute__ ((always_inline))
#else
#define MMM_MF61_INLINE inline
#endif

/* The libm fallbacks (huge, infinite and NaN arguments) are out of line and
 * marked cold, so that the compiler lays the hot path out contiguously. */
#if defined(__GNUC__)
#define MMM_MF61_COLD __attribute__ ((cold, noinline, unused))
#else
#define MMM_MF61_COLD inline
#endif

static MMM_MF61_COLD double
mmm_mf61_libm_atan (double x)
{
  return atan (x);
}

static MMM_MF61_COLD double
mmm_mf61_libm_sin (double x)
{
  return sin (x);
}

static MMM_MF61_COLD double
mmm_mf61_libm_cos (double x)
{
  return cos (x);
}

static MMM_MF61_COLD double
mmm_mf61_libm_tan (double x)
{
  return tan (x);
}

static MMM_MF61_COLD double
mmm_mf61_libm_exp (double x)
{
  return exp (x);
}

static MMM_MF61_COLD double
mmm_mf61_libm_log (double x)
{
  return log (x);
}

static MMM_MF61_COLD double
mmm_mf61_libm_pow (double x, double y)
{
  return pow (x, y);
}

/* atan nodes: |x| rounded to 5 significant bits, from 2^-10 up to 2^11. */
#define MMM_MF61_ATAN_RAW_MIN ((uint64_t)(1023 - 10) << 4)
#define MMM_MF61_ATAN_RAW_MAX ((uint64_t)(1023 + 11) << 4)

/* atan(c) for the nodes c = 2^e (1 + j/16), e = -10..10, j = 0..15, correctly
 * rounded (computed to 60 digits); entry 0 is the node c = 0. */
static MMM_MF61_INLINE double
mmm_mf61_atan_node (unsigned index)
{
  /* clang-format off */
  static const double nodes[1 + 21 * 16] = {
    0.0,
    0.0009765621895593195, 0.0010375972838879515, 0.001098632370485895, 0.0011596674488984062,
    0.0012207025186707408, 0.0012817375793481558, 0.0013427726304759077, 0.001403807671599254,
    0.0014648427022634525, 0.0015258777220137614, 0.0015869127303954397, 0.0016479477269537462,
    0.001708982711233941, 0.0017700176827812847, 0.0018310526411410375, 0.0018920875858584615,
    0.0019531225164788188, 0.0020751923336093836, 0.002197262088894843, 0.0023193317786973167,
    0.0024414013993789376, 0.002563470947301851, 0.002685540418828215, 0.0028076098103202002,
    0.0029296791181399936, 0.0030517483386497957, 0.003173817468211823, 0.0032958865031883083,
    0.003417955439941501, 0.003540024274833669, 0.0036620930042270974, 0.00378416162448409,
    0.0039062301319669718, 0.004150366794059797, 0.004394502961404579, 0.004638638604900678,
    0.004882773695447826, 0.0051269082039461554, 0.0053710421012962105, 0.005615175358398975,
    0.005859307946155889, 0.006103439835468873, 0.006347570997240346, 0.006591701402373248,
    0.006835831021771059, 0.007079959826337821, 0.007324087786978161, 0.007568214874597307,
    0.007812341060101111, 0.008300590608389356, 0.008788836199103, 0.009277077599513461,
    0.009765314576904154, 0.010253546898571133, 0.010741774331823776, 0.01122999664398544,
    0.01171821360239413, 0.012206424974403158, 0.012694630527381817, 0.013182830028716041,
    0.013671023245809065, 0.014159209946082099, 0.014647389896974984, 0.01513556286594686,
    0.015623728620476831, 0.016600037556231264, 0.017576314844495587, 0.018552558625888976,
    0.019528767041413708, 0.02050493823247637, 0.021481070340909056, 0.02245716150899057,
    0.023433209879467586, 0.02440921359557581, 0.02538517080106114, 0.026361079640200787,
    0.027336938257824413, 0.0283127447993352, 0.029288497410730974, 0.030264194238625246,
    0.031239833430268277, 0.033190931497111595, 0.03514177680279678, 0.037092354550391816,
    0.03904264995516699, 0.04099264824526378, 0.04294233466236217, 0.0448916944623465,
    0.046840712915969654, 0.04878937530951562, 0.05073766694546022, 0.05268557314313004,
    0.05463307923935948, 0.05658017058914571, 0.05852683256630177, 0.06047305056410732,
    0.06241880999595735, 0.06630889491982349, 0.07019697107187052, 0.07408292254903373,
    0.0779666338315423, 0.08184798980307655, 0.08572687577074481, 0.08960317748487175,
    0.09347678115858947, 0.09734757348722367, 0.10121544166746667, 0.10508027341632953,
    0.10894195698986579, 0.11280038120165939, 0.11665543544106935, 0.12050700969122456,
    0.12435499454676144, 0.13203976161463876, 0.13970887428916365, 0.14736148108865163,
    0.15499674192394097, 0.16261382859794857, 0.1702119252854744, 0.17779022899267607,
    0.18534794999569476, 0.19288431225797467, 0.2003985538258785, 0.207889927202263,
    0.21535769969773805, 0.22280115375939452, 0.23021958727684372, 0.23761231386547124,
    0.24497866312686414, 0.2596296294082575, 0.2741674511196588, 0.2885873618940774,
    0.3028848683749714, 0.31705575320914703, 0.3310960767041321, 0.34500217720710513,
    0.35877067027057225, 0.3723984466767542, 0.38588266939807375, 0.39922076957525254,
    0.4124104415973873, 0.42544963737004227, 0.43833655985795783, 0.4510696559885235,
    0.4636476090008061, 0.48833395105640554, 0.5123894603107377, 0.5358112379604637,
    0.5585993153435624, 0.5807563535676704, 0.6022873461349642, 0.6231993299340659,
    0.6435011087932844, 0.6632029927060933, 0.6823165548747481, 0.7008544078844502,
    0.7188299996216245, 0.7362574289814281, 0.7531512809621944, 0.7695264804056583,
    0.7853981633974483, 0.8156919233162234, 0.844153986113171, 0.870903457075653,
    0.8960553845713439, 0.9197196053504169, 0.9420000403794636, 0.9629943306809362,
    0.982793723247329, 1.0014831356942346, 1.0191413442663497, 1.0358412530088001,
    1.0516502125483738, 1.0666303653157436, 1.0808390005411683, 1.09432890732119,
    1.1071487177940904, 1.1309537439791604, 1.1525719972156676, 1.1722738811284763,
    1.1902899496825317, 1.2068173702852525, 1.2220253232109897, 1.2360594894780819,
    1.2490457723982544, 1.2610933822524404, 1.2722973952087173, 1.2827408797442708,
    1.2924966677897853, 1.3016288340091962, 1.3101939350475555, 1.3182420510168371,
    1.3258176636680326, 1.3397056595989996, 1.3521273809209546, 1.3633001003596938,
    1.373400766945016, 1.382574821490126, 1.3909428270024184, 1.3986055122719576,
    1.4056476493802699, 1.4121410646084953, 1.4181469983996315, 1.423717971406494,
    1.4288992721907328, 1.433730152484709, 1.4382447944982226, 1.442473099109102,
    1.446441332248135, 1.4536875822280324, 1.460139105621001, 1.4659193880646628,
    1.4711276743037347, 1.4758446204521403, 1.4801364395941514, 1.4840579881189115,
    1.4876550949064553, 1.4909663410826592, 1.4940244355251187, 1.4968572891369563,
    1.4994888620096063, 1.501939837493852, 1.5042281630190728, 1.5063694873693432,
    1.5083775167989393, 1.512040504079174, 1.5152978215491797, 1.5182132651839548,
    1.5208379310729538, 1.5232132235179132, 1.5253730473733196, 1.5273454314033659,
    1.5291537476963082, 1.5308176396716067, 1.5323537367737086, 1.5337762109209665,
    1.5350972141155725, 1.5363272257953886, 1.5374753309166493, 1.5385494443596428,
    1.5395564933646284, 1.5413930385908916, 1.5430256902014756, 1.5444866095419745,
    1.5458015331759765, 1.5469913006098266, 1.5480729659532555, 1.5490606199531038,
    1.5499660067586796, 1.550798992821746, 1.5515679276951895, 1.5522799247268875,
    1.5529410816553442, 1.5535566556003668, 1.554131203080956, 1.5546686929512603,
    1.5551725981744198, 1.5560915044170451, 1.5569083308639295, 1.5576391913221408,
    1.5582969777755349, 1.5588921272365868, 1.5594331795306058, 1.5599271896176263,
    1.560380036863927, 1.5607966601082315, 1.5611812384951942, 1.5615373321327735,
    1.5618679926150598, 1.5621758506827603, 1.5624631863547607, 1.5627319854881296,
    1.5629839857347956, 1.5634435181282058, 1.5638519939798812, 1.5642174743418802,
    1.5645464081731977, 1.564844016140305, 1.5651145697540492, 1.5653615976940607,
    1.5655880405558247, 1.5657963684609384, 1.5659886715282056, 1.566166730241185,
    1.5663320707377666, 1.5664860086610826, 1.566629684240633, 1.5667640905838032,
    1.5668900966629296, 1.5671198727707867, 1.5673241185266558, 1.5675068649753428,
    1.5676713369673632, 1.5678201451060698, 1.5679554253467198, 1.5680789421791201,
    1.5681921660150846, 1.5682963320032104, 1.5683924852712239, 1.5684815161146115,
    1.5685641876449314, 1.568641157717853, 1.5687129964756372, 1.5687802004943363,
    1.5688432042784177, 1.5689580935713072, 1.5690602174280426, 1.5691515914358807,
    1.5692338280664606, 1.5693082326552261, 1.569375873204787, 1.5694376319787968,
    1.5694942441974225, 1.5695463274459376, 1.5695944042967467, 1.5696389199043066,
    1.5696802558297234, 1.5697187410050946, 1.56975466050499, 1.5697882626202304,
    1.5698197646053373, 1.5698772094066542, 1.5699282714573735, 1.5699739585592303,
    1.5700150769538423, 1.5700522793131522, 1.5700860996415875, 1.570116979073319,
    1.5701452852202125, 1.570171326876277, 1.5701953653287817, 1.5702176231557952,
    1.5702382911385357, 1.5702575337435851, 1.5702754935086582, 1.570292294579515,
  };
  /* clang-format on */
  return nodes[index];
}

static MMM_MF61_INLINE double
mmm_mf61_atan (double x)
{
  double a = fabs (x);
  uint64_t bits;
  memcpy (&bits, &a, sizeof bits);
  /* Rounding the bit pattern at bit 47 rounds |x| to 5 significant bits, carries
   * into the exponent included; the top 16 bits are then the node, exactly. */
  uint64_t raw = (bits + ((uint64_t)1 << 47)) >> 48;
  if (raw >= MMM_MF61_ATAN_RAW_MAX)
    return mmm_mf61_libm_atan (x); /* |x| > 2^11, infinities, NaN: rare, leave them to libm */
  /* Below 2^-10 the node is 0 (t = |x|). Integer selects: no branch. */
  int in_table = raw >= MMM_MF61_ATAN_RAW_MIN;
  uint64_t node_bits = in_table ? raw << 48 : 0;
  unsigned index = in_table ? (unsigned)(raw - MMM_MF61_ATAN_RAW_MIN) + 1 : 0;
  double c;
  memcpy (&c, &node_bits, sizeof c);
  /* atan(a) = atan(c) + atan(t) with |t| <= 1/64 (2^-10 for the zero node), so
   * the series to t^7 leaves at most 7e-18, below 1/4 ulp of atan(c) */
  double t = (a - c) / (1.0 + a * c);
  double z = t * t;
  double poly = (-1.0 / 3 + z * (1.0 / 5)) + (z * z) * (-1.0 / 7); /* Estrin: shorter chain */
  double r = mmm_mf61_atan_node (index) + (t + t * z * poly);
  return copysign (r, x);
}

/* sin r and cos r for |r| <= pi/2: Taylor series to r^21 and r^20; the first
 * term left out is below 2e-17 at pi/2. Terms paired (Estrin) to shorten the
 * dependency chain. */
static MMM_MF61_INLINE double
mmm_mf61_sin_reduced (double r)
{
  double z = r * r;
  double z2 = z * z;
  double z4 = z2 * z2;
  double a = -1.0 / 6 + z * (1.0 / 120);                                       /* r^3, r^5 */
  double b = -1.0 / 5040 + z * (1.0 / 362880);                                 /* r^7, r^9 */
  double c = -1.0 / 39916800 + z * (1.0 / 6227020800.0);                       /* r^11, r^13 */
  double d = -1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0);           /* r^15, r^17 */
  double e = -1.0 / 121645100408832000.0 + z * (1.0 / 51090942171709440000.0); /* r^19, r^21 */
  double poly = (a + z2 * b) + z4 * ((c + z2 * d) + z4 * e);
  return r + r * z * poly;
}

static MMM_MF61_INLINE double
mmm_mf61_cos_reduced (double r)
{
  double z = r * r;
  double z2 = z * z;
  double z4 = z2 * z2;
  double a = 1.0 / 24 + z * (-1.0 / 720);                              /* r^4, r^6 */
  double b = 1.0 / 40320 + z * (-1.0 / 3628800);                       /* r^8, r^10 */
  double c = 1.0 / 479001600 + z * (-1.0 / 87178291200.0);             /* r^12, r^14 */
  double d = 1.0 / 20922789888000.0 + z * (-1.0 / 6402373705728000.0); /* r^16, r^18 */
  double e = 1.0 / 2432902008176640000.0;                              /* r^20 */
  double poly = (a + z2 * b) + z4 * ((c + z2 * d) + z4 * e);
  return 1.0 - (0.5 * z - z2 * poly);
}

/* Adding 1.5 * 2^52 rounds a double of magnitude < 2^51 to the nearest integer,
 * which then sits in the low mantissa bits: cheaper than nearbyint() without
 * SSE4.1, and branch-free. */
#define MMM_MF61_ROUND_SHIFTER 0x1.8p52

#define MMM_MF61_TRIG_MAX 1.0e6
/* pi in two parts; the first has 33 significant bits, so n * PI_1 is exact for
 * |n| < 2^20 and the reduction error stays below 1e-25. */
#define MMM_MF61_TRIG_PI_1 3.1415926534682512
#define MMM_MF61_TRIG_PI_2 1.2154201013012384e-10

/* x = n pi + r with |r| <= pi/2; returns -1 or +1 = (-1)^n, the sign of sin and
 * cos of x relative to those of r. |x| must be below MMM_MF61_TRIG_MAX. */
static MMM_MF61_INLINE double
mmm_mf61_trig_reduce (double x, double *r)
{
  static const double parity_sign[2] = { 1.0, -1.0 };
  double shifted = x * M_1_PI + MMM_MF61_ROUND_SHIFTER;
  double n = shifted - MMM_MF61_ROUND_SHIFTER;
  uint64_t bits;
  memcpy (&bits, &shifted, sizeof bits);
  *r = (x - n * MMM_MF61_TRIG_PI_1) - n * MMM_MF61_TRIG_PI_2;
  return parity_sign[bits & 1];
}

static MMM_MF61_INLINE double
mmm_mf61_sin (double x)
{
  if (!(fabs (x) < MMM_MF61_TRIG_MAX))
    return mmm_mf61_libm_sin (x); /* huge, infinite or NaN: libm */
  double r;
  double sign = mmm_mf61_trig_reduce (x, &r);
  return sign * mmm_mf61_sin_reduced (r);
}

static MMM_MF61_INLINE double
mmm_mf61_cos (double x)
{
  if (!(fabs (x) < MMM_MF61_TRIG_MAX))
    return mmm_mf61_libm_cos (x);
  double r;
  double sign = mmm_mf61_trig_reduce (x, &r);
  return sign * mmm_mf61_cos_reduced (r);
}

/* tan has period pi: no sign to fix. Beyond pi/4 it is the cotangent of
 * pi/2 - |r|, so cos near its zero keeps its relative accuracy. */
static MMM_MF61_INLINE double
mmm_mf61_tan (double x)
{
  if (!(fabs (x) < MMM_MF61_TRIG_MAX))
    return mmm_mf61_libm_tan (x);
  double r;
  mmm_mf61_trig_reduce (x, &r);
  if (fabs (r) <= M_PI_4)
    return mmm_mf61_sin_reduced (r) / mmm_mf61_cos_reduced (r);
  double u = (0.5 * MMM_MF61_TRIG_PI_1 - fabs (r)) + 0.5 * MMM_MF61_TRIG_PI_2;
  return copysign (mmm_mf61_cos_reduced (u) / mmm_mf61_sin_reduced (u), r);
}

/* exp and log, for the load exponents of Kx,kappa (PKX3, 4.E15) and My (QSY7,
 * A48): two libm calls per evaluation that also forced every live value out of
 * the registers around them.
 *
 * exp: x = k ln2 + r, |r| <= ln2/2 (ln2 in two parts; the first has 32
 * significant bits, so k ln2_hi is exact), then the Taylor series of
 * exp(r) - 1 to r^13, whose first omitted term is below 1e-17 relative; the
 * power of two goes straight into the exponent bits. Beyond |x| = 700, and for
 * NaN, libm does the work.
 *
 * log: x = 2^e m with m in [sqrt(1/2), sqrt(2)), f = m - 1 (exact) and
 * s = f / (2 + f); log m = 2 atanh(s) = f - s (f - R(s^2)) with R the series
 * 2 s^2/3 + 2 s^4/5 + ... to s^20 (|s| <= 0.172: the rest is below 4e-18
 * relative). Zero, negative, subnormal, infinite and NaN arguments go to
 * libm. */
#define MMM_MF61_LN2_HI 6.93147180369123816490e-01
#define MMM_MF61_LN2_LO 1.90821492927058770002e-10

static MMM_MF61_INLINE double
mmm_mf61_exp (double x)
{
  if (!(fabs (x) < 700.0))
    return mmm_mf61_libm_exp (x);
  double shifted = x * M_LOG2E + MMM_MF61_ROUND_SHIFTER;
  double k = shifted - MMM_MF61_ROUND_SHIFTER;
  double r = (x - k * MMM_MF61_LN2_HI) - k * MMM_MF61_LN2_LO;
  double z = r * r;
  double z2 = z * z;
  double z4 = z2 * z2;
  /* exp(r) - 1 = r + r^2 (1/2! + r/3! + ... + r^11/13!), terms paired (Estrin) */
  double a = 1.0 / 2 + r * (1.0 / 6);
  double b = 1.0 / 24 + r * (1.0 / 120);
  double c = 1.0 / 720 + r * (1.0 / 5040);
  double d = 1.0 / 40320 + r * (1.0 / 362880);
  double e = 1.0 / 3628800 + r * (1.0 / 39916800);
  double f = 1.0 / 479001600 + r * (1.0 / 6227020800.0);
  double poly = (a + z * b) + z2 * (c + z * d) + z4 * (e + z * f);
  double expm1_r = r + z * poly;
  /* 2^k, |k| <= 1010: a normal number built from its exponent bits */
  int64_t ki = (int64_t)k;
  uint64_t scale_bits = (uint64_t)(ki + 1023) << 52;
  double scale;
  memcpy (&scale, &scale_bits, sizeof scale);
  return (1.0 + expm1_r) * scale;
}

static MMM_MF61_INLINE double
mmm_mf61_log (double x)
{
  if (!(x >= 0x1p-1022 && x <= 0x1.fffffffffffffp1023))
    return mmm_mf61_libm_log (x);
  uint64_t bits;
  memcpy (&bits, &x, sizeof bits);
  /* Split off the exponent so that the mantissa lies in [sqrt(1/2), sqrt(2)):
   * adding the distance from sqrt(1/2)'s bits to 1.0's carries into the
   * exponent field exactly at the binade boundaries sqrt(2^(2j+1)). */
  const uint64_t offset = UINT64_C (0x3ff0000000000000) - UINT64_C (0x3fe6a09e667f3bcd);
  int64_t e = (int64_t)((bits + offset) >> 52) - 1023;
  uint64_t m_bits = bits - ((uint64_t)e << 52);
  double m;
  memcpy (&m, &m_bits, sizeof m);
  double f = m - 1.0;
  double s = f / (2.0 + f);
  double z = s * s;
  double z2 = z * z;
  double z4 = z2 * z2;
  double a = 2.0 / 3 + z * (2.0 / 5);
  double b = 2.0 / 7 + z * (2.0 / 9);
  double c = 2.0 / 11 + z * (2.0 / 13);
  double d = 2.0 / 15 + z * (2.0 / 17);
  double g = 2.0 / 19 + z * (2.0 / 21);
  double r = z * ((a + z2 * b) + z4 * ((c + z2 * d) + z4 * g));
  double log_m = f - s * (f - r);
  double ed = (double)e;
  return ed * MMM_MF61_LN2_HI + (ed * MMM_MF61_LN2_LO + log_m);
}

/* x^y for x > 0 as exp(y log x): the load and pressure exponents QSY7 and QSY8
 * of My (A48), where a relative error of a few ulp times |y log x| is far
 * below the model's. x <= 0, infinities and NaN go to libm's pow, whose
 * special cases (0^y, negative bases) this form does not reproduce. */
static MMM_MF61_INLINE double
mmm_mf61_pow (double x, double y)
{
  if (!(x > 0 && x <= 0x1.fffffffffffffp1023))
    return mmm_mf61_libm_pow (x, y);
  return mmm_mf61_exp (y * mmm_mf61_log (x));
}

/* sin and cos for |x| <= pi, the outer shapes sin/cos(C atan w) of shape
 * factors |C| < 2: folding about pi/2 (pi - |x|, exact by Sterbenz for
 * |x| >= pi/2, plus pi's low part) replaces the general reduction. Accurate as
 * mmm_mf61_sin/cos; NaN propagates. */
static MMM_MF61_INLINE double
mmm_mf61_sin_pi (double x)
{
  double a = fabs (x);
  double b = (MMM_MF61_TRIG_PI_1 - a) + MMM_MF61_TRIG_PI_2;
  double r = a < b ? a : b; /* sin(pi - a) = sin(a) */
  return copysign (mmm_mf61_sin_reduced (r), x);
}

static MMM_MF61_INLINE double
mmm_mf61_cos_pi (double x)
{
  double a = fabs (x);
  double b = (MMM_MF61_TRIG_PI_1 - a) + MMM_MF61_TRIG_PI_2;
  double r = a < b ? a : b;
  /* cos(pi - a) = -cos(a); the sign of pi/2 - a is wrong only where |cos| is
   * below 1e-16 */
  return copysign (mmm_mf61_cos_reduced (r), b - a);
}
