//! JSON input for `ridx encode`, `ridx unmac` and the web page: duplicate keys refused,
//! and every type error prefixed with the path of the field at fault.
//!
//! serde_json keeps the last of two equal keys without a word, so
//! `{"direction": 90, "direction": 400}` would encode 400 and a typo could
//! hide a value; [`parse`] builds the `Value` itself and refuses the second
//! key. Typed views are read with `serde_path_to_error`, whose paths
//! (`direction`, `messages[2].latitude`) go in front of serde's message.

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};
use std::string::{String, ToString};
use std::vec::Vec;

/// A JSON text as a `Value`, refusing a key repeated in one object, and
/// anything after the value but whitespace.
pub fn parse(text: &str) -> Result<Value, serde_json::Error> {
    let mut deserializer = serde_json::Deserializer::from_str(text);
    let value = UniqueKeys.deserialize(&mut deserializer)?;
    deserializer.end()?;
    Ok(value)
}

/// Deserializes a `Value`, refusing duplicate keys at every depth.
struct UniqueKeys;

impl<'de> DeserializeSeed<'de> for UniqueKeys {
    type Value = Value;
    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Value, D::Error> {
        deserializer.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for UniqueKeys {
    type Value = Value;

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.into()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_some<D: Deserializer<'de>>(self, deserializer: D) -> Result<Value, D::Error> {
        UniqueKeys.deserialize(deserializer)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element_seed(UniqueKeys)? {
            items.push(item);
        }
        Ok(Value::Array(items))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut object = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if object.contains_key(&key) {
                return Err(de::Error::custom(std::format!("duplicate key `{key}`")));
            }
            let value = map.next_value_seed(UniqueKeys)?;
            object.insert(key, value);
        }
        Ok(Value::Object(object))
    }
}

/// Why a typed view could not be read: the path of the field at fault
/// (empty for the object itself) and serde's message.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewError {
    /// `direction`, `messages[2].latitude`; empty when the object itself is at
    /// fault (a missing field).
    pub path: String,
    /// The field's name as the view declares it, when it is one.
    pub field: Option<&'static str>,
    /// serde's message.
    pub reason: String,
}

impl ViewError {
    /// The same error for the view at `prefix` (`messages[2]`).
    pub fn within(mut self, prefix: &str) -> Self {
        self.path = if self.path.is_empty() { prefix.into() } else { std::format!("{prefix}.{}", self.path) };
        self
    }
}

impl core::fmt::Display for ViewError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.path.is_empty() { f.write_str(&self.reason) } else { write!(f, "{}: {}", self.path, self.reason) }
    }
}

/// Reads `value` as the view `T`, naming the field at fault.
pub fn view<T: de::DeserializeOwned>(value: &Value) -> Result<T, ViewError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { path };
        let field = struct_fields::<T>().iter().copied().find(|f| *f == path);
        ViewError { path, field, reason: e.into_inner().to_string() }
    })
}

/// The field names a derived `Deserialize` struct declares (empty for other
/// types): what it passes to `deserialize_struct`, caught by a deserializer
/// that reads nothing.
fn struct_fields<'de, T: de::Deserialize<'de>>() -> &'static [&'static str] {
    struct Catch(&'static [&'static str]);
    impl<'de> Deserializer<'de> for &mut Catch {
        type Error = de::value::Error;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
            Err(de::Error::custom("only the field names are read"))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Self::Error> {
            self.0 = fields;
            Err(de::Error::custom("only the field names are read"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf option unit
            unit_struct newtype_struct seq tuple tuple_struct map enum identifier ignored_any
        }
    }
    let mut catch = Catch(&[]);
    let _ = T::deserialize(&mut catch);
    catch.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn duplicate_keys_are_refused_at_every_depth() {
        assert!(parse(r#"{"a":1,"b":[{"c":2,"d":3}]}"#).is_ok());
        let e = parse(r#"{"direction":90,"direction":400}"#).unwrap_err().to_string();
        assert!(e.starts_with("duplicate key `direction`"), "{e}");
        let e = parse(r#"{"messages":[{"x":1},{"x":1,"x":2}]}"#).unwrap_err().to_string();
        assert!(e.starts_with("duplicate key `x`"), "{e}");
        assert!(parse(r#"{"a":1} x"#).is_err(), "trailing characters");
        assert_eq!(parse(" [1, 2.5, null, true, \"é\"] ").unwrap(), serde_json::json!([1, 2.5, null, true, "é"]));
    }

    #[derive(serde::Deserialize, Debug)]
    #[allow(dead_code)]
    struct Probe {
        direction: Option<f32>,
        name: String,
    }

    #[test]
    fn type_errors_name_the_field() {
        let e = view::<Probe>(&serde_json::json!({"direction": "east", "name": "x"})).unwrap_err();
        assert_eq!(e.to_string(), "direction: invalid type: string \"east\", expected f32");
        assert_eq!(e.field, Some("direction"));
        let e = view::<Probe>(&serde_json::json!({"direction": 1})).unwrap_err();
        assert_eq!(e.to_string(), "missing field `name`");
        assert_eq!(e.within("messages[2]").to_string(), "messages[2]: missing field `name`");
        assert_eq!(struct_fields::<Probe>(), ["direction", "name"]);
        assert!(struct_fields::<u8>().is_empty());
    }
}
