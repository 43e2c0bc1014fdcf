//! A transmitter: physical values → the messages → a message pack → BLE
//! frames, printed as hex (from the Access Address to the CRC, as a sniffer
//! records them).
//!
//! ```text
//! cargo run --example transmitter
//! ```
//!
//! Every value goes through the crate's physical constructors, which round
//! as the reference does and refuse what does not fit (try a latitude of 91°).

use ridx::extension::{
    AirframeSize, BroadcastInterval, Candidate, Carriage, Extension, ExtensionBody, PositionError, uas_id_check,
};
use ridx::transport::ble::{self, ExtendedHeaderFields};
use ridx::transport::{BlePhy, Transport};
use ridx::*;

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // What the aircraft knows, in physical units.
    let serial = b"1581F5FKD229400B";
    let (latitude, longitude, altitude_m, height_m) = (52.0116, 4.3571, 120.0, 100.0);
    let (track_deg, ground_speed_mps, climb_mps) = (271.0, 12.5, -0.5);
    let seconds_after_hour = 612.3;
    let (airframe_m, sigma_h_m, sigma_v_m, interval_s) = (0.92, 1.9, 3.1, 0.1);

    let basic_id = BasicId::new(IdType::SERIAL_NUMBER, UaType::HELICOPTER_OR_MULTIROTOR, UasId::from_text(serial)?);
    let location = Location::default()
        .with_status(Status::AIRBORNE)
        .with_latitude(Angle::latitude("latitude", latitude)?)
        .with_longitude(Angle::longitude("longitude", longitude)?)
        .with_altitude_geo(Altitude::from_metres("altitude_geo", altitude_m)?)
        .with_height_type(HeightType::OVER_TAKEOFF)
        .with_height(Altitude::from_metres("height", height_m)?)
        .with_direction(Direction::from_degrees(track_deg)?)
        .with_speed_horizontal(HorizontalSpeed::from_metres_per_second(ground_speed_mps)?)
        .with_speed_vertical(VerticalSpeed::from_metres_per_second(climb_mps)?)
        .with_horiz_accuracy(HorizontalAccuracy::from_metres(3.0))
        .with_vert_accuracy(VerticalAccuracy::from_metres(4.0))
        .with_speed_accuracy(SpeedAccuracy::MPS_0_3)
        .with_timestamp(TenthsAfterHour::from_seconds(seconds_after_hour)?)
        .with_ts_accuracy(TimestampAccuracy::from_seconds(0.1));
    let system = System::default()
        .with_operator_location_type(OperatorLocationType::TAKEOFF)
        .with_operator_latitude(Angle::latitude("operator_latitude", 52.0110)?)
        .with_operator_longitude(Angle::longitude("operator_longitude", 4.3565)?)
        .with_area_count(1)
        .with_timestamp(Since2019(251_000_000));
    let operator_id = OperatorId::from_text(OperatorIdType::OPERATOR_ID, b"NLD-OP-77AB")?;
    // The uNMAC extension (Candidate 3: the Location's direction is the
    // track over ground), paired with this Location and this Basic ID.
    let body = ExtensionBody {
        airframe_size: Some(AirframeSize::from_metres(airframe_m)?),
        horizontal_error: Some(PositionError::from_metres(sigma_h_m)?),
        vertical_error: Some(PositionError::from_metres(sigma_v_m)?),
        interval: Some(BroadcastInterval::from_seconds(interval_s)?),
        location_timestamp: location.timestamp().raw(),
        uas_id_check: uas_id_check(&basic_id.uas_id().0),
        ..ExtensionBody::new(Candidate::Three)
    };
    let extension = Extension::new(Carriage::SelfId, body);

    // The pack, under the reference's rules (the extension is its Self-ID).
    let messages: [Message; 5] =
        [basic_id.into(), location.into(), system.into(), operator_id.into(), extension.into()];
    let pack = MessagePack::new(&messages)?.encode();
    println!("message pack ({} bytes):\n  {}", pack.as_bytes().len(), hex(pack.as_bytes()));

    // BLE 5 Coded PHY: one AUX_ADV_IND with the whole pack.
    let address = [0xC0, 0x01, 0x02, 0x03, 0x04, 0x05];
    let mut air = [0u8; 300];
    let fields = ExtendedHeaderFields { tx_power: Some(8), ..ExtendedHeaderFields::default() };
    let n = ble::build_extended(BlePhy::Coded, address, 0x0001, &fields, 0, pack.as_bytes(), &mut air)?;
    println!("\nBLE 5 AUX_ADV_IND, LE Coded ({n} bytes):\n  {}", hex(&air[..n]));
    let frame = ble::parse_link_layer(&air[..n], BlePhy::Coded)?.ok_or("not a Remote ID frame")?;
    assert_eq!((frame.transport, frame.crc_ok, frame.payload), (Transport::BleExtended, Some(true), pack.as_bytes()));

    // BLE 4 legacy: one ADV_NONCONN_IND per message, the counter counting them.
    println!("\nBLE 4 ADV_NONCONN_IND, LE 1M, one per message:");
    for (counter, message) in messages.iter().enumerate() {
        let n = ble::build_legacy(address, counter as u8, &message.encode(), &mut air)?;
        let name = message.message_type().name().unwrap_or("reserved");
        let kind = if matches!(message, Message::Extension(_)) { "unmac_extension" } else { name };
        println!("  {kind:<16} {}", hex(&air[..n]));
        let frame = ble::parse_link_layer(&air[..n], BlePhy::Le1M)?.ok_or("not a Remote ID frame")?;
        assert_eq!(Message::decode_slice(frame.payload)?, *message);
    }
    Ok(())
}
