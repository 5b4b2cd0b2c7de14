//! projectile-widget
