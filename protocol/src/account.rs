//! Accounts: an offline-mode name, or a Microsoft account for online-mode servers, signed in
//! with azalea-auth's steps (device code, Microsoft token, Xbox Live, Minecraft token,
//! profile) and cached so later runs join without signing in again.
//!
//! odyssey walks the steps itself rather than through `azalea::Account::microsoft` so that
//! the sign-in code goes to stderr (stdout carries `exec`'s and `serve`'s JSON), a sign-in
//! left unfinished ends with its own error, the cache file is the user's alone (0600 in a
//! 0700 folder), and what the cache allows is decided by one function that tests can reach.

use std::path::{Path, PathBuf};
use std::pin::Pin;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use azalea::account::{Account, AccountTrait};
use azalea::auth::cache::{CachedAccount, ExpiringValue};
use azalea::auth::certs::Certificates;
use azalea::auth::sessionserver::{self, ClientSessionServerError, SessionServerJoinOpts};
use azalea::auth::{AccessTokenResponse, AuthError};
use parking_lot::Mutex;
use uuid::Uuid;

/// How long a device-code sign-in may wait for the person (Microsoft's codes last 15 minutes).
pub const SIGN_IN_LIMIT: Duration = Duration::from_secs(15 * 60);

/// Who the bot plays as.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Auth {
    /// An offline-mode name: servers in online mode refuse it.
    Offline,
    /// A Microsoft account (the username given is its e-mail, the cache's key), its tokens
    /// cached in this file.
    Microsoft { cache_file: PathBuf },
}

#[derive(Debug, thiserror::Error)]
pub enum AccountError {
    #[error(
        "the Microsoft sign-in for {email} was not finished within {} minutes: run again for a new code",
        .limit.as_secs() / 60
    )]
    SignInTimedOut { email: String, limit: Duration },
    #[error("the Microsoft sign-in for {email} was refused: {reason}")]
    SignInRefused { email: String, reason: String },
    #[error("{email} signed in, but {reason}")]
    NoMinecraft { email: String, reason: String },
    #[error("the account cache {path}: {reason}")]
    Cache { path: PathBuf, reason: String },
}

/// What a cached account still needs before it can join.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NextStep {
    /// Its Minecraft token is valid: join with it.
    Join,
    /// Its Microsoft token is valid, its Minecraft token is not: get a new one with it.
    RenewMinecraftToken,
    /// Its Microsoft token has expired: refresh it with the refresh token (a device-code
    /// sign-in if that is refused).
    RefreshMicrosoftToken,
    /// Nothing cached for this account: sign in with a device code.
    SignIn,
}

/// The decision, at `now` (seconds since the epoch). A token counts as expired a minute
/// early, so that it does not run out between this decision and the join.
pub fn next_step(cached: Option<&CachedAccount>, now: u64) -> NextStep {
    let valid = |expires_at: u64| expires_at > now + 60;
    match cached {
        None => NextStep::SignIn,
        Some(account) if valid(account.mca.expires_at) => NextStep::Join,
        Some(account) if valid(account.msa.expires_at) => NextStep::RenewMinecraftToken,
        Some(_) => NextStep::RefreshMicrosoftToken,
    }
}

fn now() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |since| since.as_secs())
}

/// The cached account of `email`, if the cache holds one (none if the file cannot be read:
/// the sign-in that follows says why when it stores the new account).
pub async fn cached(cache_file: &Path, email: &str) -> Option<CachedAccount> {
    read_accounts(cache_file)
        .ok()?
        .into_iter()
        .find(|account| account.cache_key == email)
}

/// Every account in the cache (none if there is no file yet), in azalea-auth's format.
fn read_accounts(cache_file: &Path) -> Result<Vec<CachedAccount>, String> {
    match std::fs::read_to_string(cache_file) {
        Ok(text) => serde_json::from_str(&text).map_err(|err| {
            format!("cannot read it as an account cache ({err}); remove it to sign in afresh")
        }),
        Err(err) if err.kind() == std::io::ErrorKind::NotFound => Ok(Vec::new()),
        Err(err) => Err(format!("cannot read it: {err}")),
    }
}

/// Stores `account` under `email`, in a file only its owner can read, in a folder only its
/// owner can enter. The other accounts in it stay; a file that cannot be read as a cache is
/// left as it is and named in the error, not replaced by one holding this account alone.
///
/// Written here, not by azalea-auth's `set_account_in_cache`: that writes through tokio's
/// `File` and drops it unflushed, so a read soon after can find the file still empty (seen
/// as a cached account missing right after it was stored, in a loaded test run).
pub async fn store(
    cache_file: &Path,
    email: &str,
    account: CachedAccount,
) -> Result<(), AccountError> {
    let fail = |reason: String| AccountError::Cache {
        path: cache_file.to_path_buf(),
        reason,
    };
    if let Some(dir) = cache_file.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|err| fail(format!("cannot create its folder: {err}")))?;
        set_mode(dir, 0o700)
            .map_err(|err| fail(format!("cannot make its folder private: {err}")))?;
    }
    let mut accounts = read_accounts(cache_file).map_err(fail)?;
    accounts.retain(|cached| cached.cache_key != email);
    accounts.push(account);
    let text = serde_json::to_string_pretty(&accounts)
        .map_err(|err| fail(format!("cannot write the accounts: {err}")))?;
    // A whole file or none: written beside it, private before any token is in it, then
    // renamed over it (the rename keeps its mode).
    let partial = cache_file.with_extension("json.partial");
    std::fs::write(&partial, "")
        .and_then(|()| set_mode(&partial, 0o600))
        .and_then(|()| std::fs::write(&partial, text))
        .and_then(|()| std::fs::rename(&partial, cache_file))
        .map_err(|err| fail(format!("cannot write it: {err}")))
}

#[cfg(unix)]
fn set_mode(path: &Path, mode: u32) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode))
}

#[cfg(not(unix))]
fn set_mode(_: &Path, _: u32) -> std::io::Result<()> {
    Ok(())
}

/// A Microsoft account ready to join: signed in, from the cache or anew.
pub async fn microsoft(email: &str, cache_file: &Path) -> Result<Account, AccountError> {
    let session = sign_in(email, cache_file).await?;
    Ok(MicrosoftAccount {
        email: email.to_string(),
        cache_file: cache_file.to_path_buf(),
        username: session.username.clone(),
        session: Mutex::new(session),
        certs: Mutex::new(None),
    }
    .into())
}

#[derive(Clone, Debug)]
struct Session {
    username: String,
    uuid: Uuid,
    access_token: String,
}

async fn sign_in(email: &str, cache_file: &Path) -> Result<Session, AccountError> {
    let cached = cached(cache_file, email).await;
    let step = next_step(cached.as_ref(), now());
    tracing::debug!(email, ?step, "Microsoft account");
    if let (NextStep::Join, Some(account)) = (step, &cached) {
        return Ok(Session {
            username: account.profile.name.clone(),
            uuid: account.profile.id,
            access_token: account.mca.data.access_token.clone(),
        });
    }
    let refused = |reason: String| AccountError::SignInRefused {
        email: email.to_string(),
        reason,
    };
    let client = reqwest::Client::new();
    let msa = match (step, cached) {
        (NextStep::RenewMinecraftToken, Some(account)) => account.msa,
        (NextStep::RefreshMicrosoftToken, Some(account)) => {
            match azalea::auth::refresh_ms_auth_token(
                &client,
                &account.msa.data.refresh_token,
                None,
                None,
            )
            .await
            {
                Ok(msa) => msa,
                Err(err) => {
                    tracing::warn!(
                        "the cached Microsoft sign-in for {email} could not be refreshed ({err}): signing in again"
                    );
                    device_code(&client, email).await?
                }
            }
        }
        _ => device_code(&client, email).await?,
    };
    let minecraft = azalea::auth::get_minecraft_token(&client, &msa.data.access_token)
        .await
        .map_err(|err| match err {
            AuthError::GetMinecraftAuthToken(_) | AuthError::GetXboxLiveAuthToken(_) => {
                AccountError::NoMinecraft {
                    email: email.to_string(),
                    reason: format!("Xbox Live or Minecraft refused it: {err}"),
                }
            }
            other => refused(other.to_string()),
        })?;
    let profile = azalea::auth::get_profile(&client, &minecraft.minecraft_access_token)
        .await
        .map_err(|err| AccountError::NoMinecraft {
            email: email.to_string(),
            reason: format!("it has no Minecraft profile ({err})"),
        })?;
    let session = Session {
        username: profile.name.clone(),
        uuid: profile.id,
        access_token: minecraft.minecraft_access_token.clone(),
    };
    let account = CachedAccount {
        cache_key: email.to_string(),
        msa,
        xbl: minecraft.xbl,
        mca: minecraft.mca,
        profile,
    };
    // A cache that cannot be written costs the next run a sign-in, not this one its join.
    if let Err(err) = store(cache_file, email, account).await {
        tracing::warn!("{err}");
    }
    Ok(session)
}

/// The device-code sign-in: the code and where to enter it go to stderr.
async fn device_code(
    client: &reqwest::Client,
    email: &str,
) -> Result<ExpiringValue<AccessTokenResponse>, AccountError> {
    let refused = |reason: String| AccountError::SignInRefused {
        email: email.to_string(),
        reason,
    };
    let code = azalea::auth::get_ms_link_code(client, None, None)
        .await
        .map_err(|err| refused(err.to_string()))?;
    eprintln!(
        "odyssey: to sign in to Microsoft as {email}, open {} and enter the code {} (within {} minutes)",
        code.verification_uri,
        code.user_code,
        code.expires_in / 60
    );
    let limit = SIGN_IN_LIMIT.min(Duration::from_secs(code.expires_in.max(1)));
    match tokio::time::timeout(limit, azalea::auth::get_ms_auth_token(client, code, None)).await {
        Ok(Ok(msa)) => Ok(msa),
        Ok(Err(azalea::auth::GetMicrosoftAuthTokenError::Timeout)) | Err(_) => {
            Err(AccountError::SignInTimedOut {
                email: email.to_string(),
                limit,
            })
        }
        Ok(Err(err)) => Err(refused(err.to_string())),
    }
}

/// A signed-in Microsoft account as azalea joins with it; `refresh` signs in again through
/// the cache when a server says the token is stale.
#[derive(Debug)]
struct MicrosoftAccount {
    email: String,
    cache_file: PathBuf,
    /// The profile's name, as first signed in (it does not change within a process).
    username: String,
    session: Mutex<Session>,
    certs: Mutex<Option<Certificates>>,
}

type BoxFuture<'a, T> = Pin<Box<dyn Future<Output = T> + Send + 'a>>;

impl AccountTrait for MicrosoftAccount {
    fn username(&self) -> &str {
        &self.username
    }

    fn uuid(&self) -> Uuid {
        self.session.lock().uuid
    }

    fn access_token(&self) -> Option<String> {
        Some(self.session.lock().access_token.clone())
    }

    fn refresh(&self) -> BoxFuture<'_, Result<(), AuthError>> {
        Box::pin(async move {
            match sign_in(&self.email, &self.cache_file).await {
                Ok(session) => *self.session.lock() = session,
                Err(err) => tracing::warn!("{err}"),
            }
            Ok(())
        })
    }

    fn certs(&self) -> Option<Certificates> {
        self.certs.lock().clone()
    }

    fn set_certs(&self, certs: Certificates) {
        *self.certs.lock() = Some(certs);
    }

    fn join<'a>(
        &'a self,
        public_key: &'a [u8],
        private_key: &'a [u8; 16],
        server_id: &'a str,
        proxy: Option<reqwest::Proxy>,
    ) -> BoxFuture<'a, Result<(), ClientSessionServerError>> {
        Box::pin(async move {
            let (access_token, uuid) = {
                let session = self.session.lock();
                (session.access_token.clone(), session.uuid)
            };
            sessionserver::join(SessionServerJoinOpts {
                access_token: &access_token,
                public_key,
                private_key,
                uuid: &uuid,
                server_id,
                proxy,
            })
            .await
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cache entry as azalea-auth writes it, with the three tokens expiring when given.
    fn entry(email: &str, msa_expires: u64, mca_expires: u64) -> CachedAccount {
        serde_json::from_value(serde_json::json!({
            "cache_key": email,
            "msa": { "expires_at": msa_expires, "data": {
                "token_type": "bearer", "expires_in": 86400, "scope": "service::user.auth.xboxlive.com::MBI_SSL",
                "access_token": "msa-token", "refresh_token": "refresh-token", "user_id": "u" } },
            "xbl": { "expires_at": mca_expires, "data": { "token": "xbl-token", "user_hash": "h" } },
            "mca": { "expires_at": mca_expires, "data": {
                "username": "u", "roles": [], "access_token": "minecraft-token", "token_type": "Bearer", "expires_in": 86400 } },
            "profile": { "id": "069a79f4-44e9-4726-a5be-fca90e38aaf5", "name": "Notch", "skins": [], "capes": [] }
        }))
        .unwrap()
    }

    #[test]
    fn the_cache_decides_between_joining_renewing_refreshing_and_signing_in() {
        let now = 1_800_000_000;
        assert_eq!(next_step(None, now), NextStep::SignIn);
        assert_eq!(
            next_step(Some(&entry("a@b", now + 3600, now + 3600)), now),
            NextStep::Join
        );
        assert_eq!(
            next_step(Some(&entry("a@b", now + 3600, now - 1)), now),
            NextStep::RenewMinecraftToken
        );
        assert_eq!(
            next_step(Some(&entry("a@b", now - 1, now - 1)), now),
            NextStep::RefreshMicrosoftToken
        );
        // A token about to run out is treated as run out.
        assert_eq!(
            next_step(Some(&entry("a@b", now + 3600, now + 30)), now),
            NextStep::RenewMinecraftToken
        );
    }

    #[tokio::test]
    async fn the_cache_is_private_keeps_each_account_and_reads_back() {
        let dir = tempfile::tempdir().unwrap();
        let cache = dir.path().join("odyssey").join("microsoft-accounts.json");
        assert!(
            cached(&cache, "a@example.org").await.is_none(),
            "no file yet"
        );
        store(&cache, "a@example.org", entry("a@example.org", 10, 20))
            .await
            .unwrap();
        store(&cache, "b@example.org", entry("b@example.org", 30, 40))
            .await
            .unwrap();
        store(&cache, "a@example.org", entry("a@example.org", 50, 60))
            .await
            .unwrap();
        let a = cached(&cache, "a@example.org").await.unwrap();
        assert_eq!(
            (a.msa.expires_at, a.mca.expires_at, a.profile.name.as_str()),
            (50, 60, "Notch"),
            "replaced, not added"
        );
        assert_eq!(
            cached(&cache, "b@example.org")
                .await
                .unwrap()
                .mca
                .expires_at,
            40
        );
        assert!(cached(&cache, "c@example.org").await.is_none());
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = |path: &Path| std::fs::metadata(path).unwrap().permissions().mode() & 0o777;
            assert_eq!(mode(&cache), 0o600);
            assert_eq!(mode(cache.parent().unwrap()), 0o700);
        }
    }

    #[tokio::test]
    async fn a_cache_that_cannot_be_read_is_kept_and_named() {
        let dir = tempfile::tempdir().unwrap();
        let cache = dir.path().join("accounts.json");
        std::fs::write(&cache, "{ not a cache").unwrap();
        let err = store(&cache, "a@b", entry("a@b", 1, 1)).await.unwrap_err();
        assert!(
            err.to_string()
                .contains("cannot read it as an account cache")
                && err.to_string().contains("remove it to sign in afresh"),
            "{err}"
        );
        assert_eq!(std::fs::read_to_string(&cache).unwrap(), "{ not a cache");
    }

    #[tokio::test]
    async fn a_cache_that_cannot_be_written_says_where() {
        let dir = tempfile::tempdir().unwrap();
        let blocker = dir.path().join("not-a-folder");
        std::fs::write(&blocker, "").unwrap();
        let err = store(&blocker.join("accounts.json"), "a@b", entry("a@b", 1, 1))
            .await
            .unwrap_err();
        assert!(
            err.to_string().starts_with(&format!(
                "the account cache {}: cannot create its folder",
                blocker.join("accounts.json").display()
            )),
            "{err}"
        );
    }

    #[test]
    fn sign_in_errors_name_the_account_and_what_to_do() {
        let timed_out = AccountError::SignInTimedOut {
            email: "a@b".into(),
            limit: SIGN_IN_LIMIT,
        };
        assert_eq!(
            timed_out.to_string(),
            "the Microsoft sign-in for a@b was not finished within 15 minutes: run again for a new code"
        );
        let refused = AccountError::SignInRefused {
            email: "a@b".into(),
            reason: "authorization_declined".into(),
        };
        assert_eq!(
            refused.to_string(),
            "the Microsoft sign-in for a@b was refused: authorization_declined"
        );
        let no_game = AccountError::NoMinecraft {
            email: "a@b".into(),
            reason: "it has no Minecraft profile (404)".into(),
        };
        assert_eq!(
            no_game.to_string(),
            "a@b signed in, but it has no Minecraft profile (404)"
        );
    }
}
