"""The soft contact model: the controller's model of chapters 2-3 and appendix B of the thesis."""

from skills.contact.contact_params import ContactParams
from skills.contact.cor_solver import (
    CorEstimate,
    CorRegion,
    CorSolver,
    CorSolverConfig,
    cor_from_wrench,
)
from skills.contact.exceptions import ContactModelError
from skills.contact.grasp_estimator import GraspEstimate, GraspEstimator
from skills.contact.grasp_force import f_nls_at, min_grasp_force
from skills.contact.identification import (
    RadiusFit,
    RubFit,
    ShapeFit,
    TorqueScaleFit,
    fit_pressure_shape,
    fit_radius_model,
    fit_rub,
    fit_rub_sliding,
    fit_torque_scale,
    k_from_xi_nu,
    radius_from_penetration,
    xi_nu_from_torque,
)
from skills.contact.limit_surface import LimitSurface, LimitSurfaceCache, sigma_abs_of_wrench
from skills.contact.limit_surface_table import StarValues
from skills.contact.pivoting_controller import (
    Feasibility,
    PivotingCommand,
    PivotingConfig,
    PivotingController,
    PivotingMode,
    pivoting_force,
)
from skills.contact.planar_slider import PlanarSlider, SliderLoad, SliderState, integrate_slider
from skills.contact.pressure import (
    PressureDistribution,
    contact_radius,
    f_t_max,
    nu,
    tau_n_max,
    xi,
    xi_nu,
)
from skills.contact.slider_friction import max_dry_torque, sigma1, slip_output, torque_about_cor
from skills.contact.slip_observer import ObserverOutput, SlipObserver, WrenchMeasurement
from skills.contact.slipping_avoidance_controller import (
    THESIS_GAINS,
    DynamicGains,
    GraspForceCommand,
    SlippingAvoidanceConfig,
    SlippingAvoidanceController,
    deployed_gains,
)
from skills.contact.two_fingers import GraspWrench, combine_fingers
from skills.contact.velocity_controller import (
    VelocityCommand,
    VelocityControlConfig,
    VelocityController,
    linearized_slip_dynamics,
    load_sign,
)
from skills.contact.viscous_limit_surface import (
    Wrench,
    dry_wrench,
    friction_wrench,
    normalized_friction_wrench,
    viscous_wrench,
)

__all__ = [
    "RadiusFit",
    "RubFit",
    "TorqueScaleFit",
    "ShapeFit",
    "fit_pressure_shape",
    "fit_radius_model",
    "fit_rub",
    "fit_rub_sliding",
    "fit_torque_scale",
    "k_from_xi_nu",
    "radius_from_penetration",
    "xi_nu_from_torque",
    "THESIS_GAINS",
    "DynamicGains",
    "deployed_gains",
    "Feasibility",
    "GraspEstimate",
    "GraspEstimator",
    "GraspForceCommand",
    "PivotingCommand",
    "PivotingConfig",
    "PivotingController",
    "PivotingMode",
    "SlippingAvoidanceConfig",
    "SlippingAvoidanceController",
    "VelocityCommand",
    "VelocityControlConfig",
    "VelocityController",
    "LimitSurfaceCache",
    "load_sign",
    "f_nls_at",
    "linearized_slip_dynamics",
    "pivoting_force",
    "ContactModelError",
    "ContactParams",
    "CorEstimate",
    "CorRegion",
    "CorSolver",
    "CorSolverConfig",
    "GraspWrench",
    "LimitSurface",
    "ObserverOutput",
    "PlanarSlider",
    "SliderLoad",
    "SliderState",
    "SlipObserver",
    "WrenchMeasurement",
    "integrate_slider",
    "PressureDistribution",
    "StarValues",
    "Wrench",
    "combine_fingers",
    "contact_radius",
    "cor_from_wrench",
    "dry_wrench",
    "f_t_max",
    "friction_wrench",
    "max_dry_torque",
    "min_grasp_force",
    "normalized_friction_wrench",
    "nu",
    "sigma1",
    "sigma_abs_of_wrench",
    "slip_output",
    "tau_n_max",
    "torque_about_cor",
    "viscous_wrench",
    "xi",
    "xi_nu",
]
